// libpam/ops — co-region refinement (§3.1, Figure 5b).
//
// Crossing a rib of a quad leads into the next face of the co-region; in a
// quad the way on is the opposite rib, and a fan triangle has no other rib,
// so a co-region is a chain ending at two fan triangles or a ring of quads.
// Seen along the walk, every rib runs from the same spine side of the
// co-region to the other, which gives t a consistent meaning.
#include "ops/refine_coregion.h"

#include "journal/local_patch.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace pam {
namespace {

// The rib of quad face(h) opposite h, or invalid for a triangle.
HH opposite_rib(const PolyMesh& m, HH h) {
  if (m.valence(m.face_handle(h)) != 4) return HH();
  return m.next_halfedge_handle(m.next_halfedge_handle(h));
}

}  // namespace

CoregionWalk walk_coregion(const Mesh& mesh, FH face) {
  const PolyMesh& m = mesh.poly();
  CoregionWalk w;
  if (!face.is_valid() || std::size_t(face.idx()) >= m.n_faces()) return w;
  HH start;
  for (HH h : m.fh_range(face))
    if (mesh.kind(h) == EdgeKind::Rib) {
      start = h;
      break;
    }
  if (!start.is_valid()) return w;
  // Walk backwards from `face` to the chain's first face (or once round).
  HH h = start;
  const std::size_t limit = m.n_faces() + 1;
  std::size_t steps = 0;
  if (m.valence(face) == 4) {
    HH back = opposite_rib(m, start);
    if (mesh.kind(back) != EdgeKind::Rib) return {};
    while (true) {
      const HH o = m.opposite_halfedge_handle(back);
      const FH g = m.face_handle(o);
      if (!g.is_valid()) {
        // A boundary behind: find the fan triangle ahead instead and walk
        // from it, so the chain ends at the boundary (open at both ends is
        // not supported).
        HH ahead = start;
        std::size_t guard = 0;
        while (true) {
          const HH o2 = m.opposite_halfedge_handle(ahead);
          const FH g2 = m.face_handle(o2);
          if (!g2.is_valid() || ++guard > limit) return {};
          if (m.valence(g2) == 3) {
            start = o2;
            break;
          }
          ahead = opposite_rib(m, o2);
          if (mesh.kind(ahead) != EdgeKind::Rib) return {};
        }
        break;
      }
      if (g == face) break;  // a ring
      if (m.valence(g) == 3) {
        start = o;  // g is the first face; its only rib leads on
        break;
      }
      back = opposite_rib(m, o);
      if (mesh.kind(back) != EdgeKind::Rib || ++steps > limit) return {};
    }
  }
  // Walk forwards collecting faces and the ribs between them.
  h = start;
  steps = 0;
  while (true) {
    const FH f = m.face_handle(h);
    w.faces.push_back(f);
    if (mesh.kind(h) != EdgeKind::Rib || ++steps > limit) return {};
    w.ribs.push_back(h);
    const HH o = m.opposite_halfedge_handle(h);
    const FH g = m.face_handle(o);
    if (!g.is_valid()) {  // a boundary rib of an open PAM
      if (m.valence(m.face_handle(start)) != 3) return {};  // open at both ends
      w.open_end = true;
      return w;
    }
    if (g == m.face_handle(start) && m.valence(g) == 4 && o == opposite_rib(m, start)) {
      w.closed = true;
      return w;
    }
    if (m.valence(g) == 3) {
      w.faces.push_back(g);
      return w;
    }
    h = opposite_rib(m, o);
    if (!h.is_valid()) return {};
  }
}

RefineCoregionResult refine_coregion(Mesh& mesh, Journal* journal, FH face, double t) {
  if (!std::isfinite(t) || !(t > 0 && t < 1))
    throw std::invalid_argument("refine_coregion: t must lie strictly between 0 and 1, got " +
                                std::to_string(t));
  PolyMesh& m = mesh.poly();
  if (!face.is_valid() || std::size_t(face.idx()) >= m.n_faces())
    throw std::invalid_argument("refine_coregion: face " + std::to_string(face.idx()) +
                                " out of range (" + std::to_string(m.n_faces()) + " faces)");
  const CoregionWalk w = walk_coregion(mesh, face);
  if (w.faces.empty())
    throw std::domain_error("refine_coregion: the co-region of face " + std::to_string(face.idx()) +
                            " is not a chain or ring of faces joined across ribs");
  for (FH f : w.faces) {
    int ribs = 0, n = 0;
    for (HH h : m.fh_range(f)) {
      ribs += mesh.kind(h) == EdgeKind::Rib;
      ++n;
    }
    if (!((n == 4 && ribs == 2) || (n == 3 && ribs == 1)))
      throw std::domain_error("refine_coregion: face " + std::to_string(f.idx()) +
                              " is neither a ring quad nor a fan triangle");
  }
  const std::size_t r = w.ribs.size();
  std::vector<VH> touched;
  int min_from = INT32_MAX, min_to = INT32_MAX;
  for (HH h : w.ribs) {
    touched.push_back(m.from_vertex_handle(h));
    touched.push_back(m.to_vertex_handle(h));
    min_from = std::min(min_from, m.from_vertex_handle(h).idx());
    min_to = std::min(min_to, m.to_vertex_handle(h).idx());
  }
  const double s = min_to < min_from ? 1 - t : t;
  // Poles of the end triangles change valence: their stars are touched too.
  for (FH f : w.faces)
    if (m.valence(f) == 3)
      for (VH v : m.fv_range(f)) touched.push_back(v);

  LocalEdit edit(mesh, touched);
  RefineCoregionResult result;
  try {
    for (HH h : w.ribs) {
      const VH v = m.add_vertex((1 - s) * m.point(m.from_vertex_handle(h)) + s * m.point(m.to_vertex_handle(h)));
      const EH e = m.edge_handle(h);
      m.split_edge(e, v);
      mesh.kinds_data()[e.idx()] = EdgeKind::Rib;
      mesh.kinds_data()[m.n_edges() - 1] = EdgeKind::Rib;
      result.new_vertices.push_back(v);
    }
    // Each face now holds one or two new vertices: join the two of a quad;
    // join a triangle's one to its pole (the vertex opposite its rib).
    for (std::size_t i = 0; i < w.faces.size(); ++i) {
      const FH f = w.faces[i];
      const bool has_prev = w.closed || i > 0, has_next = w.closed || i < r;
      VH a = has_prev ? result.new_vertices[(i + r - 1) % r] : VH();
      VH b = has_next ? result.new_vertices[i % r] : VH();
      if (!a.is_valid() || !b.is_valid()) {
        const VH mid = a.is_valid() ? a : b;
        // The pole: the vertex of f two steps after mid.
        HH into;
        for (HH h : m.fh_range(f))
          if (m.to_vertex_handle(h) == mid) into = h;
        const VH pole = m.to_vertex_handle(m.next_halfedge_handle(m.next_halfedge_handle(into)));
        a = mid;
        b = pole;
      }
      HH in, out;
      for (HH h : m.fh_range(f)) {
        if (m.to_vertex_handle(h) == a) in = h;
        if (m.from_vertex_handle(h) == b) out = h;
      }
      if (!in.is_valid() || !out.is_valid())
        throw std::logic_error("refine_coregion: split vertices not found in face " + std::to_string(f.idx()));
      const HH added = m.insert_edge(in, out);
      mesh.kinds_data()[m.edge_handle(added).idx()] = EdgeKind::Spine;
    }
  } catch (...) {
    edit.rollback();
    throw;
  }
  auto step = edit.finish("refine co-region");
  if (journal) journal->record(std::move(step));
  return result;
}

}  // namespace pam
