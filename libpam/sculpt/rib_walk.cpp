// libpam/sculpt — rib loop walks.
#include "sculpt/rib_walk.h"

#include <stdexcept>
#include <string>

namespace pam {

std::vector<HH> rib_loop_walk(const Mesh& mesh, VH v) {
  const PolyMesh& m = mesh.poly();
  const std::string name = "vertex " + std::to_string(v.idx());
  if (!v.is_valid() || std::size_t(v.idx()) >= m.n_vertices()) throw std::invalid_argument(name + " is out of range");
  std::vector<HH> walk;
  VH cur = v;
  HH came;
  for (std::size_t guard = 0; guard <= m.n_vertices(); ++guard) {
    HH next;
    int ribs = 0;
    for (HH o : m.voh_range(cur)) {
      if (m.is_boundary(o) || m.is_boundary(m.opposite_halfedge_handle(o)))
        throw std::invalid_argument("the rib loop through " + name + " lies on a boundary (vertex " +
                                    std::to_string(cur.idx()) + ")");
      if (mesh.kind(o) != EdgeKind::Rib) continue;
      ++ribs;
      if (o != m.opposite_halfedge_handle(came) && !next.is_valid()) next = o;
    }
    if (ribs == 0) throw std::invalid_argument(name + " is a pole; it lies on no rib loop");
    if (ribs != 2)
      throw std::invalid_argument("the rib loop through " + name + " meets a junction at vertex " +
                                  std::to_string(cur.idx()) + " (" + std::to_string(ribs) + " rib edges)");
    walk.push_back(next);
    cur = m.to_vertex_handle(next);
    came = next;
    if (cur == v) return walk;
  }
  throw std::logic_error("rib_loop_walk: the loop does not close");
}

std::vector<VH> spine_neighbours(const Mesh& mesh, const std::vector<HH>& walk, bool left) {
  const PolyMesh& m = mesh.poly();
  std::vector<VH> out;
  out.reserve(walk.size());
  for (HH h : walk) {
    // In face(h) the edge before h ends at h's origin; around a regular
    // vertex it is the spine on h's left side.
    const HH in_face = left ? m.prev_halfedge_handle(h) : m.next_halfedge_handle(m.opposite_halfedge_handle(h));
    out.push_back(left ? m.from_vertex_handle(in_face) : m.to_vertex_handle(in_face));
  }
  return out;
}

double walk_length(const Mesh& mesh, const std::vector<HH>& walk) {
  const PolyMesh& m = mesh.poly();
  double len = 0;
  for (HH h : walk) len += (m.point(m.to_vertex_handle(h)) - m.point(m.from_vertex_handle(h))).norm();
  return len;
}

OpenMesh::Vec3d walk_centroid(const Mesh& mesh, const std::vector<HH>& walk) {
  const PolyMesh& m = mesh.poly();
  OpenMesh::Vec3d c(0, 0, 0);
  for (HH h : walk) c += m.point(m.from_vertex_handle(h));
  return walk.empty() ? c : c / double(walk.size());
}

}  // namespace pam
