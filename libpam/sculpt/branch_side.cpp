// libpam/sculpt — branch sides.
#include "sculpt/branch_side.h"

#include "sculpt/pick.h"
#include "sculpt/rib_walk.h"

#include <deque>
#include <stdexcept>
#include <string>
#include <unordered_set>

namespace pam {
namespace {

using Vec = OpenMesh::Vec3d;

Vec centroid(const PolyMesh& m, FH f) {
  Vec c(0, 0, 0);
  int n = 0;
  for (VH v : m.fv_range(f)) c += m.point(v), ++n;
  return c / double(n);
}

}  // namespace

std::vector<FH> branch_faces(const Mesh& mesh, HH rib, const std::vector<HH>& loop) {
  const PolyMesh& m = mesh.poly();
  std::unordered_set<int> cut;
  for (HH h : loop) cut.insert(m.edge_handle(h).idx());
  std::vector<FH> order{m.face_handle(rib)};
  std::unordered_set<int> seen{order[0].idx()};
  const FH other = m.opposite_face_handle(rib);
  for (std::size_t i = 0; i < order.size(); ++i)
    for (HH h : m.fh_range(order[i])) {
      if (cut.count(m.edge_handle(h).idx())) continue;
      const FH g = m.opposite_face_handle(h);
      if (!g.is_valid() || !seen.insert(g.idx()).second) continue;
      if (g == other)
        throw std::domain_error("the rib loop does not separate the model, so neither of its sides is a branch");
      order.push_back(g);
    }
  return order;
}

HH branch_side(const Mesh& mesh, VH pin, const std::optional<Vec>& side) {
  const PolyMesh& m = mesh.poly();
  if (!pin.is_valid() || std::size_t(pin.idx()) >= m.n_vertices())
    throw std::invalid_argument("pin vertex " + std::to_string(pin.idx()) + " is out of range");
  if (is_pole(mesh, pin))
    throw std::invalid_argument("pin vertex " + std::to_string(pin.idx()) +
                                " is a pole; pin a vertex of a rib loop");
  if (side) {
    // The rib half-edge (either direction) whose face lies most towards it.
    const Vec p = m.point(pin);
    Vec to = *side - p;
    HH best;
    double best_dot = -std::numeric_limits<double>::infinity();
    for (HH h : m.voh_range(pin)) {
      if (mesh.kind(h) != EdgeKind::Rib) continue;
      for (HH g : {h, m.opposite_halfedge_handle(h)}) {
        const FH f = m.face_handle(g);
        if (!f.is_valid()) continue;
        Vec d = centroid(m, f) - p;
        const double len = d.norm();
        if (!(len > 0)) continue;
        const double dot = OpenMesh::dot(d / len, to);
        if (dot > best_dot) best_dot = dot, best = g;
      }
    }
    if (!best.is_valid()) throw std::invalid_argument("pin vertex " + std::to_string(pin.idx()) + " has no rib edge with a face");
    return best;
  }
  const std::vector<HH> loop = rib_loop_walk(mesh, pin);  // throws at a junction
  // Grow both sides one face at a time; the first to run out is smaller.
  std::unordered_set<int> cut;
  for (HH h : loop) cut.insert(m.edge_handle(h).idx());
  const HH sides[2] = {loop[0], m.opposite_halfedge_handle(loop[0])};
  std::deque<FH> queue[2];
  std::unordered_set<int> seen[2];
  for (int s = 0; s < 2; ++s) {
    queue[s].push_back(m.face_handle(sides[s]));
    seen[s].insert(queue[s].front().idx());
  }
  while (true) {
    for (int s = 0; s < 2; ++s) {
      if (queue[s].empty()) return sides[s];
      const FH f = queue[s].front();
      queue[s].pop_front();
      for (HH h : m.fh_range(f)) {
        if (cut.count(m.edge_handle(h).idx())) continue;
        const FH g = m.opposite_face_handle(h);
        if (!g.is_valid() || !seen[s].insert(g.idx()).second) continue;
        if (seen[1 - s].count(g.idx()))
          throw std::domain_error("the rib loop through vertex " + std::to_string(pin.idx()) +
                                  " does not separate the model, so neither side is a branch");
        queue[s].push_back(g);
      }
    }
  }
}

}  // namespace pam
