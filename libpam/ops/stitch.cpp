// libpam/ops — stitching two boundary loops (§3.1).
//
// First loop b_i: p_i -> p_i+1, second loop c_j: q_j -> q_j+1, with p_i meeting
// q_(r-i). Then c_(r-i-1) runs p_i+1 -> p_i, the reverse of b_i: b_i's slot
// replaces the twin of c_(r-i-1) in the face beyond, the second loop's edges
// and vertices go, and every half-edge that ended at a q ends at its p.
#include "ops/stitch.h"

#include "journal/local_patch.h"
#include "ops/incise.h"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <unordered_set>

namespace pam {
namespace {

std::string s(long long v) { return std::to_string(v); }

}  // namespace

Renumbering stitch_boundaries(Mesh& mesh, Journal* journal, HH first, HH second, int rotation) {
  PolyMesh& m = mesh.poly();
  for (HH h : {first, second})
    if (!h.is_valid() || std::size_t(h.idx()) >= m.n_halfedges() || !m.is_boundary(h))
      throw std::invalid_argument("stitch_boundaries: half-edge " + s(h.idx()) + " is not a boundary half-edge");
  const std::vector<HH> b = boundary_loop(m, first), c = boundary_loop(m, second);
  if (std::find(b.begin(), b.end(), second) != b.end())
    throw std::invalid_argument("stitch_boundaries: both half-edges are on the same boundary loop");
  if (b.size() != c.size())
    throw std::invalid_argument("stitch_boundaries: the loops have " + s(b.size()) + " and " + s(c.size()) +
                                " edges; refine one side's co-regions first");
  for (const auto* loop : {&b, &c})
    for (HH h : *loop)
      if (mesh.kind(h) != EdgeKind::Rib)
        throw std::invalid_argument("stitch_boundaries: boundary edge " + s(m.edge_handle(h).idx()) +
                                    " is a spine; only rib loops can be stitched");
  const int n = int(b.size());
  std::vector<VH> p(n), q(n);
  std::unordered_set<int> ps;
  for (int i = 0; i < n; ++i) {
    p[i] = m.from_vertex_handle(b[i]);
    ps.insert(p[i].idx());
  }
  for (int i = 0; i < n; ++i) {
    q[i] = m.from_vertex_handle(c[((rotation - i) % n + n) % n]);  // the q meeting p_i
    if (ps.count(q[i].idx()))
      throw std::domain_error("stitch_boundaries: the loops share vertex " + s(q[i].idx()) +
                              "; stitching would pinch it");
  }
  // The second loop's half-edge reversing b_i runs q_(i+1) -> q_i.
  std::vector<HH> rev(n);
  for (int i = 0; i < n; ++i) {
    rev[i] = m.find_halfedge(q[(i + 1) % n], q[i]);
    if (!rev[i].is_valid() || !m.is_boundary(rev[i]))
      throw std::logic_error("stitch_boundaries: loop walk mismatch");
  }
  // No vertex may be joined twice to a neighbour after the merge.
  for (int i = 0; i < n; ++i) {
    std::vector<int> np;
    for (HH h : m.voh_range(p[i])) np.push_back(m.to_vertex_handle(h).idx());
    std::unordered_set<int> qs_map;
    for (HH h : m.voh_range(q[i])) {
      const VH u = m.to_vertex_handle(h);
      if (u == q[(i + 1) % n] || u == q[(i + n - 1) % n]) continue;  // loop edges that merge
      if (std::find(np.begin(), np.end(), u.idx()) != np.end())
        throw std::domain_error("stitch_boundaries: vertices " + s(p[i].idx()) + " and " + s(q[i].idx()) +
                                " share neighbour " + s(u.idx()) + "; the stitch would make a double edge");
    }
  }

  std::vector<VH> touched(p);
  touched.insert(touched.end(), q.begin(), q.end());
  LocalEdit edit(mesh, touched);
  Renumbering ren;
  try {
    std::unordered_set<int> dying;
    for (HH h : rev) dying.insert(m.edge_handle(h).idx());
    for (int i = 0; i < n; ++i) {
      m.set_point(p[i], 0.5 * (m.point(p[i]) + m.point(q[i])));
      for (HH h : m.voh_range(q[i])) {
        const HH in = m.opposite_halfedge_handle(h);
        if (!dying.count(m.edge_handle(in).idx())) m.set_vertex_handle(in, p[i]);
      }
    }
    std::vector<HH> tn(n), tp(n);
    std::vector<FH> tf(n);
    for (int i = 0; i < n; ++i) {
      const HH t = m.opposite_halfedge_handle(rev[i]);
      tn[i] = m.next_halfedge_handle(t);
      tp[i] = m.prev_halfedge_handle(t);
      tf[i] = m.face_handle(t);
    }
    for (int i = 0; i < n; ++i) {
      const HH t = m.opposite_halfedge_handle(rev[i]);
      m.set_face_handle(b[i], tf[i]);
      m.set_next_halfedge_handle(b[i], tn[i]);
      m.set_next_halfedge_handle(tp[i], b[i]);
      if (m.halfedge_handle(tf[i]) == t) m.set_halfedge_handle(tf[i], b[i]);
      m.set_halfedge_handle(p[i], b[i]);
    }
    std::vector<int> dv, de(dying.begin(), dying.end());
    for (VH v : q) dv.push_back(v.idx());
    ren = remove_unlinked(mesh, edit, dv, de, {});
  } catch (...) {
    edit.rollback();
    throw;
  }
  auto step = edit.finish("stitch");
  if (journal) journal->record(std::move(step));
  return ren;
}

}  // namespace pam
