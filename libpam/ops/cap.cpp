// libpam/ops — capping a boundary loop with a fan (§3.1).
//
// Each boundary half-edge u -> v becomes the rib of triangle (u, v, pole);
// OpenMesh's add_face links the triangles to the existing boundary, and the
// LocalEdit around the loop's stars records what it rewires.
#include "ops/cap.h"

#include "journal/local_patch.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace pam {

VH cap_boundary(Mesh& mesh, Journal* journal, HH boundary, std::optional<OpenMesh::Vec3d> pole) {
  PolyMesh& m = mesh.poly();
  if (!boundary.is_valid() || std::size_t(boundary.idx()) >= m.n_halfedges() || !m.is_boundary(boundary))
    throw std::invalid_argument("cap_boundary: half-edge " + std::to_string(boundary.idx()) +
                                " is not a boundary half-edge");
  std::vector<HH> loop;
  HH h = boundary;
  do {
    if (mesh.kind(h) != EdgeKind::Rib)
      throw std::invalid_argument("cap_boundary: boundary edge " + std::to_string(m.edge_handle(h).idx()) +
                                  " is a spine; a fan caps a loop of rib edges");
    loop.push_back(h);
    h = m.next_halfedge_handle(h);
  } while (h != boundary && loop.size() <= m.n_halfedges());
  if (loop.size() < 3)
    throw std::invalid_argument("cap_boundary: the boundary loop has " + std::to_string(loop.size()) +
                                " edges; a fan needs at least 3");
  OpenMesh::Vec3d p(0, 0, 0);
  std::vector<VH> ring;
  for (HH b : loop) {
    ring.push_back(m.from_vertex_handle(b));
    p += m.point(ring.back());
  }
  p /= double(loop.size());
  if (pole) {
    p = *pole;
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
      throw std::invalid_argument("cap_boundary: the pole position is not finite");
  }
  LocalEdit edit(mesh, ring);
  VH apex;
  try {
    apex = m.add_vertex(p);
    const std::size_t first_edge = m.n_edges();
    for (HH b : loop) {
      const FH f = m.add_face(m.from_vertex_handle(b), m.to_vertex_handle(b), apex);
      if (!f.is_valid())
        throw std::invalid_argument("cap_boundary: the fan could not be linked at edge " +
                                    std::to_string(m.edge_handle(b).idx()));
    }
    for (std::size_t e = first_edge; e < m.n_edges(); ++e) mesh.kinds_data()[e] = EdgeKind::Spine;
  } catch (...) {
    edit.rollback();
    throw;
  }
  auto step = edit.finish("cap");
  if (journal) journal->record(std::move(step));
  return apex;
}

}  // namespace pam
