// libpam/ops — co-region contraction (§3.1).
//
// In every face of the co-region pick a rib k on the walk; the spine after k
// survives and the spine before k dies: once the ribs collapse, the two run
// between the same merged vertices in the same direction, so the survivor's
// half-edge slot takes the dying one's twin's place in the face beyond. For
// a fan triangle the two spines meet at the pole, which loses one spine.
#include "ops/contract_coregion.h"

#include "journal/local_patch.h"
#include "ops/refine_coregion.h"

#include <stdexcept>
#include <string>
#include <unordered_set>

namespace pam {
namespace {

std::string s(long long v) { return std::to_string(v); }

}  // namespace

ContractResult contract_coregion(Mesh& mesh, Journal* journal, FH face) {
  PolyMesh& m = mesh.poly();
  if (!face.is_valid() || std::size_t(face.idx()) >= m.n_faces())
    throw std::invalid_argument("contract_coregion: face " + s(face.idx()) + " out of range (" +
                                s(m.n_faces()) + " faces)");
  const CoregionWalk w = walk_coregion(mesh, face);
  if (w.faces.empty())
    throw std::domain_error("contract_coregion: the co-region of face " + s(face.idx()) +
                            " is not a chain or ring of faces joined across ribs");
  const std::size_t nf = w.faces.size(), nr = w.ribs.size();
  std::vector<VH> keep_v(nr), dead_v(nr);
  std::unordered_set<int> rib_vertices;
  for (std::size_t i = 0; i < nr; ++i) {
    keep_v[i] = m.from_vertex_handle(w.ribs[i]);
    dead_v[i] = m.to_vertex_handle(w.ribs[i]);
    if (!rib_vertices.insert(keep_v[i].idx()).second || !rib_vertices.insert(dead_v[i].idx()).second)
      throw std::domain_error("contract_coregion: the co-region of face " + s(face.idx()) +
                              " touches itself at vertex " + s(keep_v[i].idx()) +
                              "; contracting it would not leave a manifold");
    // Each rib loop loses one vertex: it needs at least 4.
    int loop_ribs = 0;
    for (HH h : m.voh_range(keep_v[i])) loop_ribs += mesh.kind(h) == EdgeKind::Rib;
    if (loop_ribs == 2) {
      int length = 0;
      HH h = w.ribs[i];
      do {
        ++length;
        // Next rib along the loop: the one leaving to(h) that is not h's twin.
        HH next_rib;
        for (HH o : m.voh_range(m.to_vertex_handle(h)))
          if (mesh.kind(o) == EdgeKind::Rib && o != m.opposite_halfedge_handle(h)) next_rib = o;
        h = next_rib;
      } while (h.is_valid() && h != w.ribs[i] && length < 4);
      if (length < 4)
        throw std::domain_error("contract_coregion: the rib loop through vertex " + s(keep_v[i].idx()) +
                                " has only " + s(length) +
                                " edges; removing one would leave a degenerate loop");
    }
  }
  // Per face: its key rib (on the walk), the surviving spine after it and the
  // dying spine before it.
  std::vector<HH> keep(nf), gone(nf);
  std::unordered_set<int> dying_edges;
  std::vector<VH> poles;
  for (std::size_t i = 0; i < nf; ++i) {
    const HH k = i < nr ? w.ribs[i] : m.opposite_halfedge_handle(w.ribs[i - 1]);
    keep[i] = m.next_halfedge_handle(k);
    gone[i] = m.prev_halfedge_handle(k);
    dying_edges.insert(m.edge_handle(gone[i]).idx());
    if (m.valence(w.faces[i]) == 3) {
      const VH p = m.to_vertex_handle(keep[i]);
      poles.push_back(p);
      if (m.valence(p) <= 3)
        throw std::domain_error("contract_coregion: pole " + s(p.idx()) + " has only " +
                                s(m.valence(p)) + " spines; a fan needs at least 3");
    }
  }
  for (HH h : w.ribs) dying_edges.insert(m.edge_handle(h).idx());

  std::vector<VH> touched(keep_v.begin(), keep_v.end());
  touched.insert(touched.end(), dead_v.begin(), dead_v.end());
  touched.insert(touched.end(), poles.begin(), poles.end());
  for (std::size_t i = 0; i < nf; ++i)
    for (VH v : m.fv_range(w.faces[i])) touched.push_back(v);
  LocalEdit edit(mesh, touched);
  ContractResult result;
  try {
    // Vertices whose out-half-edge may die get a surviving one, chosen now
    // while the stars are intact (its origin becomes the merged vertex).
    std::vector<std::pair<VH, HH>> new_out;
    auto survivor = [&](VH v) {
      for (HH h : m.voh_range(v))
        if (!dying_edges.count(m.edge_handle(h).idx())) return h;
      return HH();
    };
    for (std::size_t i = 0; i < nr; ++i) {
      HH h = survivor(keep_v[i]);
      if (!h.is_valid()) h = survivor(dead_v[i]);
      // A boundary vertex keeps a boundary out-half-edge (OpenMesh's
      // convention): after the collapse, the one following the removed
      // boundary half-edge.
      if (w.open_end && i + 1 == nr)
        h = m.next_halfedge_handle(m.opposite_halfedge_handle(w.ribs[i]));
      new_out.emplace_back(keep_v[i], h);
    }
    for (VH p : poles) new_out.emplace_back(p, survivor(p));
    for (const auto& [v, h] : new_out)
      if (!h.is_valid())
        throw std::domain_error("contract_coregion: vertex " + s(v.idx()) + " would lose every edge");

    for (std::size_t i = 0; i < nr; ++i) {
      m.set_point(keep_v[i], 0.5 * (m.point(keep_v[i]) + m.point(dead_v[i])));
      for (HH h : m.voh_range(dead_v[i])) {
        const HH in = m.opposite_halfedge_handle(h);
        if (!dying_edges.count(m.edge_handle(in).idx())) m.set_vertex_handle(in, keep_v[i]);
      }
    }
    std::vector<HH> twins(nf);
    for (std::size_t i = 0; i < nf; ++i) twins[i] = m.opposite_halfedge_handle(gone[i]);
    take_places(m, keep, twins);
    if (w.open_end) {
      // The collapsed boundary rib leaves its boundary loop.
      const HH b = m.opposite_halfedge_handle(w.ribs.back());
      m.set_next_halfedge_handle(m.prev_halfedge_handle(b), m.next_halfedge_handle(b));
    }
    for (const auto& [v, h] : new_out) m.set_halfedge_handle(v, h);
    for (std::size_t i = 0; i < nr; ++i) {
      std::unordered_set<int> seen;
      for (HH h : m.voh_range(keep_v[i]))
        if (!seen.insert(m.to_vertex_handle(h).idx()).second)
          throw std::domain_error("contract_coregion: vertex " + s(keep_v[i].idx()) +
                                  " would be joined twice to vertex " +
                                  s(m.to_vertex_handle(h).idx()) + " (not a manifold PAM)");
    }
    std::vector<int> dv, de(dying_edges.begin(), dying_edges.end()), df;
    for (VH v : dead_v) dv.push_back(v.idx());
    for (FH f : w.faces) df.push_back(f.idx());
    result.renumbering = remove_unlinked(mesh, edit, dv, de, df);
  } catch (...) {
    edit.rollback();
    throw;
  }
  auto step = edit.finish("contract co-region");
  if (journal) journal->record(std::move(step));
  return result;
}

}  // namespace pam
