// libpam/ops — moving one connected component into its own mesh.
#include "ops/split_component.h"

#include "journal/local_patch.h"
#include "mesh/build_mesh.h"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <unordered_map>

namespace pam {

SplitResult split_component(Mesh& mesh, Journal* journal, FH face) {
  PolyMesh& m = mesh.poly();
  if (!face.is_valid() || std::size_t(face.idx()) >= m.n_faces())
    throw std::invalid_argument("split_component: face " + std::to_string(face.idx()) + " out of range");
  // Flood the component over faces (O(component)).
  std::vector<int> faces{face.idx()};
  std::unordered_map<int, std::uint32_t> vmap;  // mesh vertex -> piece vertex
  std::vector<int> vertices, edges;
  std::unordered_map<int, bool> seen_face{{face.idx(), true}}, seen_edge;
  for (std::size_t at = 0; at < faces.size(); ++at) {
    const FH f(faces[at]);
    for (HH h : m.fh_range(f)) {
      const int v = m.to_vertex_handle(h).idx();
      if (vmap.emplace(v, std::uint32_t(vertices.size())).second) vertices.push_back(v);
      if (seen_edge.emplace(m.edge_handle(h).idx(), true).second) edges.push_back(m.edge_handle(h).idx());
      const FH g = m.opposite_face_handle(h);
      if (g.is_valid() && seen_face.emplace(g.idx(), true).second) faces.push_back(g.idx());
    }
  }
  if (faces.size() == m.n_faces())
    throw std::invalid_argument("split_component: the component of face " + std::to_string(face.idx()) +
                                " is the whole mesh; cut it first (pam_mesh_incise with a closed loop)");
  // The piece: its faces in flood order, its vertices in first-use order.
  PolygonArrays a;
  for (int v : vertices) {
    const auto& p = m.point(VH(v));
    a.positions.insert(a.positions.end(), {p[0], p[1], p[2]});
  }
  for (int f : faces) {
    std::uint32_t n = 0;
    for (VH v : m.fv_range(FH(f))) {
      a.indices.push_back(vmap[v.idx()]);
      ++n;
    }
    a.sizes.push_back(n);
  }
  SplitResult result;
  result.piece = build_unlabelled(a.positions, a.sizes, a.indices);
  for (int e : edges) {
    const HH h = m.halfedge_handle(EH(e), 0);
    const HH t = result.piece.poly().find_halfedge(VH(int(vmap[m.from_vertex_handle(h).idx()])),
                                                   VH(int(vmap[m.to_vertex_handle(h).idx()])));
    result.piece.kinds_data()[result.piece.poly().edge_handle(t).idx()] = mesh.kind(EH(e));
  }
  result.piece.topology_changed();
  // Delete it from the mesh: nothing outside refers to a separate component.
  std::vector<VH> vs;
  for (int v : vertices) vs.emplace_back(v);
  LocalEdit edit(mesh, vs);
  try {
    result.renumbering = remove_unlinked(mesh, edit, vertices, edges, faces);
  } catch (...) {
    edit.rollback();
    throw;
  }
  auto step = edit.finish("split component");
  if (journal) journal->record(std::move(step));
  return result;
}

}  // namespace pam
