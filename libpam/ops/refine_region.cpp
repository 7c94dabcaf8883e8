// libpam/ops — region refinement (§3.1, Figure 5a).
//
// A region is a ring of faces joined across spine edges; in every face the
// half-edge after a rib is a spine, and crossing that spine leads to the next
// face of the ring. Refinement splits each spine edge once and then each face
// once, between the two new vertices on its sides: a quad becomes two quads;
// a fan triangle becomes a quad and a smaller fan triangle.
#include "ops/refine_region.h"

#include "journal/local_patch.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace pam {

RegionWalk walk_region(const Mesh& mesh, FH face) {
  const PolyMesh& m = mesh.poly();
  RegionWalk w;
  if (!face.is_valid() || std::size_t(face.idx()) >= m.n_faces()) return w;
  const unsigned n = m.valence(face);
  if (n != 3 && n != 4) return w;
  HH h0;
  for (HH h : m.fh_range(face))
    if (mesh.kind(h) == EdgeKind::Rib && mesh.kind(m.next_halfedge_handle(h)) == EdgeKind::Spine) {
      h0 = h;
      break;
    }
  if (!h0.is_valid()) return w;
  w.polar = n == 3;
  HH h = h0;
  const std::size_t limit = m.n_faces();
  do {
    FH f = m.face_handle(h);
    if (m.valence(f) != n || mesh.kind(h) != EdgeKind::Rib) return {};
    const HH spine = m.next_halfedge_handle(h);
    if (mesh.kind(spine) != EdgeKind::Spine) return {};
    w.faces.push_back(f);
    w.ribs.push_back(h);
    if (w.faces.size() > limit) return {};
    h = m.next_halfedge_handle(m.opposite_halfedge_handle(spine));
    if (!m.face_handle(h).is_valid()) return {};
  } while (h != h0);
  return w;
}

RefineRegionResult refine_region(Mesh& mesh, Journal* journal, FH face, double t) {
  if (!std::isfinite(t) || !(t > 0 && t < 1))
    throw std::invalid_argument("refine_region: t must lie strictly between 0 and 1, got " +
                                std::to_string(t));
  PolyMesh& m = mesh.poly();
  if (!face.is_valid() || std::size_t(face.idx()) >= m.n_faces())
    throw std::invalid_argument("refine_region: face " + std::to_string(face.idx()) +
                                " out of range (" + std::to_string(m.n_faces()) + " faces)");
  const RegionWalk w = walk_region(mesh, face);
  if (w.faces.empty())
    throw std::domain_error("refine_region: the region of face " + std::to_string(face.idx()) +
                            " is not a closed ring of quads or fan of triangles");
  const std::size_t n = w.faces.size();

  // Spine k joins face k to face k+1: from its rib-side vertex to the other.
  std::vector<VH> from(n), to(n), region_vertices;
  for (std::size_t k = 0; k < n; ++k) {
    const HH s = m.next_halfedge_handle(w.ribs[k]);
    from[k] = m.from_vertex_handle(s);
    to[k] = m.to_vertex_handle(s);
    region_vertices.push_back(from[k]);
    region_vertices.push_back(to[k]);
  }
  // Measure t from the rib side of a fan, and from the side with the
  // smallest vertex id of a ring (so the result does not depend on `face`).
  bool flip = false;
  if (!w.polar) {
    int min_from = INT32_MAX, min_to = INT32_MAX;
    for (std::size_t k = 0; k < n; ++k) {
      min_from = std::min(min_from, from[k].idx());
      min_to = std::min(min_to, to[k].idx());
    }
    flip = min_to < min_from;
  }
  const double s = flip ? 1 - t : t;

  LocalEdit edit(mesh, region_vertices);
  RefineRegionResult result;
  try {
    for (std::size_t k = 0; k < n; ++k) {
      const OpenMesh::Vec3d p = (1 - s) * m.point(from[k]) + s * m.point(to[k]);
      const VH v = m.add_vertex(p);
      const EH e = m.edge_handle(m.next_halfedge_handle(w.ribs[k]));
      m.split_edge(e, v);
      // Both halves of a spine are spines (the new edge is appended).
      mesh.kinds_data()[e.idx()] = EdgeKind::Spine;
      mesh.kinds_data()[m.n_edges() - 1] = EdgeKind::Spine;
      result.new_vertices.push_back(v);
    }
    // Split every face between the new vertex on its previous spine (k-1)
    // and the one on its next spine (k); the new edge is a rib.
    for (std::size_t k = 0; k < n; ++k) {
      const VH prev_v = result.new_vertices[(k + n - 1) % n], next_v = result.new_vertices[k];
      HH in, out;
      for (HH h : m.fh_range(w.faces[k])) {
        if (m.to_vertex_handle(h) == prev_v) in = h;
        if (m.from_vertex_handle(h) == next_v) out = h;
      }
      if (!in.is_valid() || !out.is_valid())
        throw std::logic_error("refine_region: split vertices not found in face " +
                               std::to_string(w.faces[k].idx()));
      const HH added = m.insert_edge(in, out);
      mesh.kinds_data()[m.edge_handle(added).idx()] = EdgeKind::Rib;
    }
  } catch (...) {
    edit.rollback();
    throw;
  }
  auto step = edit.finish("refine region");
  if (journal) journal->record(std::move(step));
  return result;
}

}  // namespace pam
