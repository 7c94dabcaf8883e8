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
#include <unordered_map>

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

UncapResult uncap_pole(Mesh& mesh, Journal* journal, VH pole) {
  PolyMesh& m = mesh.poly();
  const std::string name = "uncap_pole: vertex " + std::to_string(pole.idx());
  if (!pole.is_valid() || std::size_t(pole.idx()) >= m.n_vertices())
    throw std::invalid_argument(name + " is out of range");
  std::vector<HH> spines, ribs;  // ribs[i]: the far edge of fan face i, inside it
  std::vector<VH> ring;
  for (HH h : m.voh_range(pole)) {
    if (mesh.kind(h) != EdgeKind::Spine || m.is_boundary(h) || m.is_boundary(m.opposite_halfedge_handle(h)))
      throw std::invalid_argument(name + " is not a pole of a closed fan");
    spines.push_back(h);
    ring.push_back(m.to_vertex_handle(h));
    const HH far = m.next_halfedge_handle(h);
    if (m.next_halfedge_handle(m.next_halfedge_handle(far)) != h || mesh.kind(far) != EdgeKind::Rib ||
        m.is_boundary(m.opposite_halfedge_handle(far)))
      throw std::invalid_argument(name + "'s fan is not made of triangles with interior rib edges");
    ribs.push_back(far);
  }
  if (spines.size() < 3) throw std::invalid_argument(name + " is not a pole");
  std::vector<VH> touched = ring;
  touched.push_back(pole);
  LocalEdit edit(mesh, touched);
  UncapResult out;
  try {
    // far = (a -> b) inside face (pole, a, b); its boundary successor is the
    // far edge that starts at b.
    std::unordered_map<int, HH> starting;
    for (HH r : ribs) starting[m.from_vertex_handle(r).idx()] = r;
    std::vector<int> faces, edges;
    for (HH r : ribs) {
      faces.push_back(m.face_handle(r).idx());
      const auto it = starting.find(m.to_vertex_handle(r).idx());
      if (it == starting.end()) throw std::invalid_argument(name + "'s fan does not close");
      m.set_next_halfedge_handle(r, it->second);  // also sets prev
      m.set_face_handle(r, FH());
      m.set_halfedge_handle(m.from_vertex_handle(r), r);
    }
    for (HH h : spines) edges.push_back(m.edge_handle(h).idx());
    out.boundary = ribs.front();
    out.renumbering = remove_unlinked(mesh, edit, {pole.idx()}, edges, faces);
    for (auto [from, to] : out.renumbering.edges)
      if (from == out.boundary.idx() >> 1) {
        out.boundary = HH(2 * to + (out.boundary.idx() & 1));
        break;
      }
  } catch (...) {
    edit.rollback();
    throw;
  }
  auto step = edit.finish("uncap pole");
  if (journal) journal->record(std::move(step));
  return out;
}

}  // namespace pam
