// libpam/ops — incision along a rib path (§3.1, Figure 5c).
//
// For path half-edges h_i (v_i-1 -> v_i, their faces on side A) with twins
// o_i (faces G_i on side B): h_i keeps its edge and o_i becomes a boundary
// half-edge of side A; a new edge (x_i, y_i) takes o_i's place in G_i (x_i)
// and bounds side B (y_i). Interior path vertices are copied for side B; the
// boundary loop runs o_n ... o_1 along A and y_1 ... y_n along B.
#include "ops/incise.h"

#include "journal/local_patch.h"
#include "ops/remove_elements.h"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <unordered_set>

namespace pam {
namespace {

std::string s(long long v) { return std::to_string(v); }

}  // namespace

InciseResult incise(Mesh& mesh, Journal* journal, const std::vector<VH>& path) {
  PolyMesh& m = mesh.poly();
  if (path.size() < 2) throw std::invalid_argument("incise: the path needs at least two vertices");
  const std::size_t n = path.size() - 1;
  // A closed path (last vertex = first) cuts a whole loop: every vertex is
  // copied and the cut leaves two boundary loops.
  const bool closed = path.size() >= 4 && path.front() == path.back();
  std::unordered_set<int> seen;
  for (std::size_t i = 0; i < (closed ? n : n + 1); ++i) {
    const VH v = path[i];
    if (!v.is_valid() || std::size_t(v.idx()) >= m.n_vertices())
      throw std::invalid_argument("incise: vertex " + s(v.idx()) + " out of range");
    if (!seen.insert(v.idx()).second)
      throw std::invalid_argument("incise: vertex " + s(v.idx()) + " appears twice in the path");
  }
  std::vector<HH> h(n + 1), o(n + 1);  // 1-based
  for (std::size_t i = 1; i <= n; ++i) {
    h[i] = m.find_halfedge(path[i - 1], path[i]);
    if (!h[i].is_valid())
      throw std::invalid_argument("incise: vertices " + s(path[i - 1].idx()) + " and " +
                                  s(path[i].idx()) + " are not joined by an edge");
    if (mesh.kind(h[i]) != EdgeKind::Rib)
      throw std::invalid_argument("incise: edge " + s(path[i - 1].idx()) + "-" + s(path[i].idx()) +
                                  " is a spine; an incision follows rib edges");
    o[i] = m.opposite_halfedge_handle(h[i]);
    if (m.is_boundary(h[i]) || m.is_boundary(o[i]))
      throw std::invalid_argument("incise: edge " + s(path[i - 1].idx()) + "-" + s(path[i].idx()) +
                                  " is already on a boundary");
  }
  for (VH v : path)
    if (m.is_boundary(v))
      throw std::invalid_argument("incise: vertex " + s(v.idx()) + " is already on a boundary");
  // Side B's incoming half-edges at each copied vertex, by rotating from
  // o_i (leaving v_i) through side B until o_i+1 (entering v_i).
  std::vector<std::vector<HH>> redirect(n + 1);
  const std::size_t first_copy = closed ? 0 : 1;
  for (std::size_t i = first_copy; i < n; ++i) {
    HH g = o[i == 0 ? n : i];
    for (std::size_t guard = 0;; ++guard) {
      const HH p = m.prev_halfedge_handle(g);
      if (p == o[i + 1]) break;
      if (p == h[i] || guard > m.valence(path[i]))
        throw std::invalid_argument("incise: the path turns back at vertex " + s(path[i].idx()) +
                                    "; it must follow one side of a rib loop");
      redirect[i].push_back(p);
      g = m.opposite_halfedge_handle(p);
    }
  }

  LocalEdit edit(mesh, path);
  InciseResult result;
  try {
    std::vector<VH> w(n + 1);
    w[0] = path[0];
    w[n] = path[n];
    for (std::size_t i = first_copy; i < n; ++i) {
      // Copy first: add_vertex may reallocate the array the point lives in.
      const OpenMesh::Vec3d p = m.point(path[i]);
      w[i] = m.add_vertex(p);
      result.new_vertices.push_back(w[i]);
    }
    if (closed) w[n] = w[0];
    std::vector<HH> x(n + 1), y(n + 1);
    for (std::size_t i = 1; i <= n; ++i) {
      // new_edge(a, b): first half-edge a -> b, second b -> a.
      x[i] = m.new_edge(w[i], w[i - 1]);
      y[i] = m.opposite_halfedge_handle(x[i]);
      mesh.kinds_data()[m.edge_handle(x[i]).idx()] = EdgeKind::Rib;
    }
    for (std::size_t i = first_copy; i < n; ++i)
      for (HH p : redirect[i]) m.set_vertex_handle(p, w[i]);
    // x_i replaces o_i in G_i; the neighbours may be o's of the path.
    take_places(m, {x.begin() + 1, x.end()}, {o.begin() + 1, o.end()});
    // Open path, one loop: o_n -> ... -> o_1 -> y_1 -> ... -> y_n -> o_n.
    // Closed path, two: o_n -> ... -> o_1 -> o_n and y_1 -> ... -> y_n -> y_1.
    for (std::size_t i = 1; i <= n; ++i) m.set_face_handle(o[i], FH());
    for (std::size_t i = n; i > 1; --i) m.set_next_halfedge_handle(o[i], o[i - 1]);
    m.set_next_halfedge_handle(o[1], closed ? o[n] : y[1]);
    for (std::size_t i = 1; i < n; ++i) m.set_next_halfedge_handle(y[i], y[i + 1]);
    m.set_next_halfedge_handle(y[n], closed ? y[1] : o[n]);
    // Boundary vertices point at their outgoing boundary half-edge.
    for (std::size_t i = 1; i <= n; ++i) m.set_halfedge_handle(path[i], o[i]);
    for (std::size_t i = 0; i < n; ++i) m.set_halfedge_handle(w[i], y[i + 1]);
    result.boundary = o[n];
    result.other_boundary = closed ? y[1] : HH();
  } catch (...) {
    edit.rollback();
    throw;
  }
  auto step = edit.finish("incise");
  if (journal) journal->record(std::move(step));
  return result;
}

std::vector<HH> boundary_loop(const PolyMesh& m, HH b) {
  std::vector<HH> loop;
  HH h = b;
  do {
    loop.push_back(h);
    h = m.next_halfedge_handle(h);
  } while (h != b && loop.size() <= m.n_halfedges());
  return loop;
}

std::vector<std::vector<HH>> boundary_loops(const Mesh& mesh) {
  const PolyMesh& m = mesh.poly();
  std::vector<std::vector<HH>> loops;
  std::vector<std::uint8_t> seen(m.n_halfedges(), 0);
  for (HH h : m.halfedges()) {
    if (!m.is_boundary(h) || seen[h.idx()]) continue;
    std::vector<HH> loop = boundary_loop(m, h);
    for (HH g : loop) seen[g.idx()] = 1;
    loops.push_back(std::move(loop));
  }
  return loops;
}

}  // namespace pam
