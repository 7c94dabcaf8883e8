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
#include <unordered_map>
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
  std::vector<std::pair<VH, VH>> merges;
  for (int i = 0; i < n; ++i) merges.emplace_back(q[i], p[i]);
  return zip_boundary(mesh, journal, b, rev, merges, "stitch");
}

Renumbering zip_boundary(Mesh& mesh, Journal* journal, const std::vector<HH>& kept,
                         const std::vector<HH>& gone, const std::vector<std::pair<VH, VH>>& merges,
                         const std::string& name) {
  PolyMesh& m = mesh.poly();
  const std::size_t n = kept.size();
  // No vertex may be joined twice to a neighbour after the merge: a merged
  // pair's neighbours, mapped through the merge, must not meet except along
  // the boundary edges that are being identified.
  std::unordered_map<int, int> to_keep;
  for (auto [dead, keep] : merges) to_keep[dead.idx()] = keep.idx();
  auto mapped = [&](VH v) {
    auto it = to_keep.find(v.idx());
    return it == to_keep.end() ? v.idx() : it->second;
  };
  std::unordered_set<long long> glued;  // identified boundary edges, as mapped vertex pairs
  for (HH h : kept) {
    const int a = mapped(m.from_vertex_handle(h)), b = mapped(m.to_vertex_handle(h));
    glued.insert((long long)std::min(a, b) << 32 | std::max(a, b));
  }
  for (auto [dead, keep] : merges) {
    std::vector<int> nk;
    for (HH h : m.voh_range(keep)) nk.push_back(mapped(m.to_vertex_handle(h)));
    for (HH h : m.voh_range(dead)) {
      const int u = mapped(m.to_vertex_handle(h)), k = keep.idx();
      if (u == k)
        throw std::domain_error(name + ": vertices " + s(keep.idx()) + " and " + s(dead.idx()) +
                                " are joined by an edge; merging them would collapse it");
      if (glued.count((long long)std::min(u, k) << 32 | std::max(u, k))) continue;
      if (std::find(nk.begin(), nk.end(), u) != nk.end())
        throw std::domain_error(name + ": vertices " + s(keep.idx()) + " and " + s(dead.idx()) +
                                " share neighbour " + s(u) + "; merging them would make a double edge");
    }
  }

  std::vector<VH> touched;
  for (auto [dead, keep] : merges) {
    touched.push_back(dead);
    touched.push_back(keep);
  }
  for (HH h : kept) touched.push_back(m.from_vertex_handle(h));
  LocalEdit edit(mesh, touched);
  Renumbering ren;
  try {
    std::unordered_set<int> dying;
    for (HH h : gone) dying.insert(m.edge_handle(h).idx());
    for (auto [dead, keep] : merges) {
      m.set_point(keep, 0.5 * (m.point(keep) + m.point(dead)));
      for (HH h : m.voh_range(dead)) {
        const HH in = m.opposite_halfedge_handle(h);
        if (!dying.count(m.edge_handle(in).idx())) m.set_vertex_handle(in, keep);
      }
    }
    std::vector<HH> twins(n);
    for (std::size_t i = 0; i < n; ++i) twins[i] = m.opposite_halfedge_handle(gone[i]);
    take_places(m, kept, twins);
    // The loops are closed now: every vertex on them is interior. A vertex
    // that only ends kept half-edges (the fold's far end) may still point at
    // a dying one: give it the twin of a kept half-edge.
    for (HH h : kept) {
      const VH to = m.to_vertex_handle(h);
      if (dying.count(m.edge_handle(m.halfedge_handle(to)).idx()))
        m.set_halfedge_handle(to, m.opposite_halfedge_handle(h));
    }
    for (HH h : kept) m.set_halfedge_handle(m.from_vertex_handle(h), h);
    std::vector<int> dv, de(dying.begin(), dying.end());
    for (auto [dead, keep] : merges) dv.push_back(dead.idx());
    ren = remove_unlinked(mesh, edit, dv, de, {});
  } catch (...) {
    edit.rollback();
    throw;
  }
  auto step = edit.finish(name);
  if (journal) journal->record(std::move(step));
  return ren;
}

}  // namespace pam
