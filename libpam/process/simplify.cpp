// libpam/process — simplification by contraction (§5).
#include "process/simplify.h"

#include "ops/contract_coregion.h"
#include "ops/contract_region.h"

#include <algorithm>
#include <stdexcept>
#include <unordered_map>
#include <vector>

namespace pam {

SimplifyResult simplify(Mesh& pam, Journal* journal, const SimplifyOptions& o) {
  SimplifyResult result;
  std::uint32_t removals = 0;
  auto done = [&] {
    return (o.target_faces > 0 && pam.n_faces() <= o.target_faces) || removals >= o.max_removals;
  };
  while (!done()) {
    const Structure& st = pam.structure();
    const PolyMesh& m = pam.poly();
    struct Candidate {
      double cost;
      bool region;
      int face;  // a face of it
    };
    // Longest spine of each annular region, longest rib of each co-region.
    std::vector<double> region_cost(st.region_kind.size(), 0), coregion_cost(st.coregion_count, 0);
    std::vector<int> region_face(st.region_kind.size(), -1), coregion_face(st.coregion_count, -1);
    std::vector<std::vector<int>> region_faces(st.region_kind.size()), coregion_faces(st.coregion_count);
    for (FH f : m.faces()) {
      const std::uint32_t r = st.face_region[std::size_t(f.idx())], c = st.face_coregion[std::size_t(f.idx())];
      region_face[r] = f.idx();
      coregion_face[c] = f.idx();
      region_faces[r].push_back(f.idx());
      coregion_faces[c].push_back(f.idx());
      for (HH h : m.fh_range(f)) {
        const double len = (m.point(m.to_vertex_handle(h)) - m.point(m.from_vertex_handle(h))).norm();
        double& cost = pam.is_spine(m.edge_handle(h)) ? region_cost[r] : coregion_cost[c];
        cost = std::max(cost, len);
      }
    }
    std::vector<Candidate> candidates;
    if (o.regions)
      for (std::size_t r = 0; r < region_cost.size(); ++r)
        if (st.region_kind[r] == RegionKind::Annular) candidates.push_back({region_cost[r], true, region_face[r]});
    if (o.coregions)
      for (std::size_t c = 0; c < coregion_cost.size(); ++c) candidates.push_back({coregion_cost[c], false, coregion_face[c]});
    std::sort(candidates.begin(), candidates.end(), [](const Candidate& a, const Candidate& b) {
      return a.cost < b.cost || (a.cost == b.cost && a.face < b.face);
    });
    // This round's batch: the cheapest tenth, each touching no vertex star
    // another has touched (contractions move vertices and rewrite stars).
    std::vector<std::uint8_t> touched(m.n_vertices(), 0);
    std::vector<int> batch_faces;
    std::vector<bool> batch_region;
    const std::size_t limit = std::max<std::size_t>(1, candidates.size() / 10);
    for (const Candidate& c : candidates) {
      if (batch_faces.size() >= limit) break;
      const std::vector<int>& faces = c.region ? region_faces[st.face_region[std::size_t(c.face)]]
                                               : coregion_faces[st.face_coregion[std::size_t(c.face)]];
      bool free = true;
      for (int f : faces)
        for (VH v : m.fv_range(FH(f)))
          for (VH w : m.vv_range(v)) free = free && !touched[std::size_t(w.idx())] && !touched[std::size_t(v.idx())];
      if (!free) continue;
      for (int f : faces)
        for (VH v : m.fv_range(FH(f))) {
          touched[std::size_t(v.idx())] = 1;
          for (VH w : m.vv_range(v)) touched[std::size_t(w.idx())] = 1;
        }
      batch_faces.push_back(c.face);
      batch_region.push_back(c.region);
    }
    // Apply, following each contraction's renumbering of faces.
    std::unordered_map<int, std::size_t> pending;
    for (std::size_t i = 0; i < batch_faces.size(); ++i) pending[batch_faces[i]] = i;
    std::uint32_t progress = 0;
    for (std::size_t i = 0; i < batch_faces.size() && !done(); ++i) {
      pending.erase(batch_faces[i]);
      try {
        const ContractResult r = batch_region[i] ? contract_region(pam, journal, FH(batch_faces[i]))
                                                 : contract_coregion(pam, journal, FH(batch_faces[i]));
        ++removals, ++progress;
        ++(batch_region[i] ? result.regions_removed : result.coregions_removed);
        for (auto [from, to] : r.renumbering.faces)
          if (auto it = pending.find(from); it != pending.end()) {
            const std::size_t k = it->second;
            pending.erase(it);
            batch_faces[k] = to;
            pending[to] = k;
          }
      } catch (const std::domain_error&) {
        ++result.refused;
      }
    }
    if (progress == 0) break;  // every candidate would break the PAM
  }
  return result;
}

}  // namespace pam
