// libpam/sculpt — branch deletion (§6), over remove_feature (§3.1), which
// cuts the loop, deletes the far side and caps or zips the hole.
#include "sculpt/branch_delete.h"

#include "mesh/errors.h"
#include "ops/remove_feature.h"
#include "sculpt/branch_side.h"
#include "sculpt/pick.h"

#include <stdexcept>
#include <string>
#include <unordered_map>
#include <vector>

namespace pam {
namespace {

using Vec = OpenMesh::Vec3d;

// Append the moves of `ren` to `into` (old id, id now), chaining a move of
// a vertex already moved. The entries are found by their current id through
// a hash map, so merging k moves costs O(k), not O(k^2) (a 20k-vertex
// branch renumbers thousands of survivors).
void merge(std::vector<std::pair<std::uint32_t, std::uint32_t>>& into, const Renumbering& ren, std::size_t n_before) {
  std::unordered_multimap<std::uint32_t, std::size_t> at;  // current id -> entries of `into`
  at.reserve(into.size() + ren.vertices.size());
  for (std::size_t i = 0; i < into.size(); ++i) at.emplace(into[i].second, i);
  std::vector<std::size_t> moved;
  for (auto [from, to] : ren.vertices) {
    if (std::size_t(from) >= n_before) continue;  // made and moved inside the operation
    const auto [lo, hi] = at.equal_range(std::uint32_t(from));
    moved.clear();
    for (auto it = lo; it != hi; ++it) moved.push_back(it->second);
    at.erase(lo, hi);
    for (std::size_t i : moved) into[i].second = std::uint32_t(to);
    if (moved.empty()) {
      into.emplace_back(std::uint32_t(from), std::uint32_t(to));
      moved.push_back(into.size() - 1);
    }
    for (std::size_t i : moved) at.emplace(std::uint32_t(to), i);
  }
}

DeleteResult delete_one(Mesh& mesh, Journal& scratch, VH pin, const std::optional<Vec>& side) {
  const PolyMesh& m = mesh.poly();
  const std::size_t nv = m.n_vertices();
  const HH rib = branch_side(mesh, pin, side);
  const RemoveFeatureResult r = remove_feature(mesh, &scratch, rib);
  DeleteResult out;
  out.removed_faces = r.removed_faces;
  out.removed_vertices = nv + (r.pole.is_valid() ? 1 : 0) - m.n_vertices();
  if (r.pole.is_valid()) out.poles.push_back(std::uint32_t(r.pole.idx()));
  merge(out.renumbered, r.renumbering, nv);
  return out;
}

}  // namespace

DeleteResult delete_branch(Mesh& mesh, Journal* journal, VH pin, const std::optional<Vec>& side,
                           const std::optional<MirrorPlane>& mirror) {
  const PolyMesh& m = mesh.poly();
  if (!pin.is_valid() || std::size_t(pin.idx()) >= m.n_vertices())
    throw OutOfRangeError("pin vertex " + std::to_string(pin.idx()) + " out of range (" +
                          std::to_string(m.n_vertices()) + " vertices)");
  if (side && !(std::isfinite((*side)[0]) && std::isfinite((*side)[1]) && std::isfinite((*side)[2])))
    throw NonFiniteError("the side point is not finite");
  std::optional<MirrorPlane> plane;
  std::uint32_t twin = std::uint32_t(-1);
  Vec twin_at(0, 0, 0);
  if (mirror) {
    plane = checked_plane(*mirror);
    if (const auto t = nearest_vertex(mesh, reflect_point(*plane, m.point(pin))); t && *t != std::uint32_t(pin.idx())) {
      twin = *t;
      twin_at = m.point(VH(int(twin)));
    }
  }
  Journal scratch;
  scratch.set_budget(SIZE_MAX);
  DeleteResult out;
  try {
    out = delete_one(mesh, scratch, pin, side);
    if (twin != std::uint32_t(-1)) {
      // Follow the twin through the first deletion's renumbering; skip it if
      // it went with the first branch.
      std::uint32_t t = twin;
      for (auto [from, to] : out.renumbered)
        if (from == t) t = to;
      if (t < m.n_vertices() && m.point(VH(int(t))) == twin_at) {
        std::optional<Vec> side2;
        if (side) side2 = reflect_point(*plane, *side);
        const std::size_t nv = m.n_vertices();
        DeleteResult r2 = delete_one(mesh, scratch, VH(int(t)), side2);
        out.removed_faces += r2.removed_faces;
        out.removed_vertices += r2.removed_vertices;
        for (std::uint32_t& p : out.poles)
          for (auto [from, to] : r2.renumbered)
            if (p == from) p = to;
        out.poles.insert(out.poles.end(), r2.poles.begin(), r2.poles.end());
        Renumbering ren;
        for (auto [from, to] : r2.renumbered) ren.vertices.emplace_back(int(from), int(to));
        merge(out.renumbered, ren, nv);
        out.mirrored = true;
      }
    }
  } catch (...) {
    scratch.undo_all(mesh);
    throw;
  }
  if (journal) journal->absorb(std::move(scratch), "delete branch");
  return out;
}

DeleteResult delete_branch_at(Mesh& mesh, Journal* journal, const PickIndex& index, const Camera& camera,
                              const TouchSample& pin, std::span<const TouchSample> swipe, double pick_pixels,
                              const std::optional<MirrorPlane>& mirror) {
  check_samples(std::span<const TouchSample>(&pin, 1), 1, "pin");
  check_samples(swipe, 0, "swipe");
  const auto v = pick_vertex(mesh, index, camera, pin.x, pin.y, pick_pixels);
  if (!v)
    throw std::invalid_argument("the pin at (" + std::to_string(pin.x) + ", " + std::to_string(pin.y) +
                                ") is not within " + std::to_string(pick_pixels) +
                                " pixels of a visible vertex of the model");
  Vec sum(0, 0, 0);
  int hits = 0;
  for (const TouchSample& s : swipe)
    if (const auto h = pick_surface(mesh, index, camera, s.x, s.y)) sum += h->point, ++hits;
  std::optional<Vec> side;
  if (hits > 0) side = sum / double(hits);
  return delete_branch(mesh, journal, VH(int(v->vertex)), side, mirror);
}

}  // namespace pam
