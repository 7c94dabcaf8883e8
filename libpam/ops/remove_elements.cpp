// libpam/ops — dense-id deletion by moving the last element into each hole.
//
// Freed ids are processed in decreasing order, so the last element is never
// one still waiting to be removed; after each move the arrays shrink by one.
#include "ops/remove_elements.h"

#include <algorithm>
#include <functional>
#include <stdexcept>

namespace pam {
namespace {

void descending_unique(std::vector<int>& ids, std::size_t n, const char* what) {
  std::sort(ids.begin(), ids.end(), std::greater<>());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  for (int id : ids)
    if (id < 0 || std::size_t(id) >= n)
      throw std::logic_error(std::string("remove_unlinked: ") + what + " id out of range");
}

}  // namespace

Renumbering remove_unlinked(Mesh& mesh, LocalEdit& edit, std::vector<int> vertices,
                            std::vector<int> edges, std::vector<int> faces) {
  PolyMesh& m = mesh.poly();
  Renumbering ren;
  std::size_t nv = m.n_vertices(), ne = m.n_edges(), nf = m.n_faces();
  descending_unique(vertices, nv, "vertex");
  descending_unique(edges, ne, "edge");
  descending_unique(faces, nf, "face");

  for (int x : faces) {
    const int last = int(--nf);
    if (x == last) continue;
    const FH from(last), to(x);
    for (VH v : m.fv_range(from)) edit.touch(v);
    const HH h0 = m.halfedge_handle(from);
    m.set_halfedge_handle(to, h0);
    HH h = h0;
    do {
      m.set_face_handle(h, to);
      h = m.next_halfedge_handle(h);
    } while (h != h0);
    ren.faces.emplace_back(last, x);
  }

  EdgeKind* kinds = mesh.kinds_data();
  for (int x : edges) {
    const int last = int(--ne);
    if (x == last) continue;
    const EH from(last);
    edit.touch(m.from_vertex_handle(m.halfedge_handle(from, 0)));
    edit.touch(m.to_vertex_handle(m.halfedge_handle(from, 0)));
    // Move both half-edges' records, then point every neighbour at the new ids.
    auto moved = [&](HH h) -> HH {
      if (h.idx() >> 1 == last) return HH(2 * x + (h.idx() & 1));
      return h;
    };
    struct Rec {
      HH next, prev;
      VH to;
      FH face;
    } rec[2];
    for (int s = 0; s < 2; ++s) {
      const HH h(2 * last + s);
      rec[s] = {moved(m.next_halfedge_handle(h)), moved(m.prev_halfedge_handle(h)),
                m.to_vertex_handle(h), m.face_handle(h)};
    }
    for (int s = 0; s < 2; ++s) {
      const HH old_h(2 * last + s), new_h(2 * x + s);
      const VH from_v = m.to_vertex_handle(HH(2 * last + (1 - s)));
      if (m.halfedge_handle(from_v) == old_h) m.set_halfedge_handle(from_v, new_h);
      if (rec[s].face.is_valid() && m.halfedge_handle(rec[s].face) == old_h)
        m.set_halfedge_handle(rec[s].face, new_h);
    }
    for (int s = 0; s < 2; ++s) {
      const HH new_h(2 * x + s);
      m.set_vertex_handle(new_h, rec[s].to);
      m.set_face_handle(new_h, rec[s].face);
      m.set_next_halfedge_handle(new_h, rec[s].next);
      m.set_next_halfedge_handle(rec[s].prev, new_h);  // also sets prev(new_h)
    }
    kinds[x] = kinds[last];
    ren.edges.emplace_back(last, x);
  }

  for (int x : vertices) {
    const int last = int(--nv);
    if (x == last) continue;
    const VH from(last), to(x);
    edit.touch(from);
    for (HH h : m.voh_range(from)) m.set_vertex_handle(m.opposite_halfedge_handle(h), to);
    m.set_halfedge_handle(to, m.halfedge_handle(from));
    m.set_point(to, m.point(from));
    ren.vertices.emplace_back(last, x);
  }
  m.resize(nv, ne, nf);
  mesh.topology_changed();
  return ren;
}

void take_places(PolyMesh& m, const std::vector<HH>& takers, const std::vector<HH>& replaced) {
  const std::size_t n = takers.size();
  std::vector<HH> next(n), prev(n);
  std::vector<FH> face(n);
  for (std::size_t i = 0; i < n; ++i) {
    next[i] = m.next_halfedge_handle(replaced[i]);
    prev[i] = m.prev_halfedge_handle(replaced[i]);
    face[i] = m.face_handle(replaced[i]);
  }
  for (std::size_t i = 0; i < n; ++i) {
    m.set_face_handle(takers[i], face[i]);
    m.set_next_halfedge_handle(takers[i], next[i]);
    m.set_next_halfedge_handle(prev[i], takers[i]);
    if (face[i].is_valid() && m.halfedge_handle(face[i]) == replaced[i])
      m.set_halfedge_handle(face[i], takers[i]);
  }
}

}  // namespace pam
