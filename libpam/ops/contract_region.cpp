// libpam/ops — region contraction (§3.1).
//
// Annular region, face k: rib r_k (a_k -> a_k+1) on side A, spine to side B,
// rib t_k (b_k+1 -> b_k), spine back. Merging b_k into a_k makes t_k's
// outer twin T_k (b_k -> b_k+1) run a_k -> a_k+1 beside r_k, so r_k's slot
// takes T_k's place in the face beyond and the edges of t_k and the spines go.
// Polar region: the fan's loop vertices merge into the pole; each quad of the
// next ring loses its rib on the loop and becomes a fan triangle.
#include "ops/contract_region.h"

#include "journal/local_patch.h"
#include "ops/refine_region.h"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <unordered_set>

namespace pam {
namespace {

std::string s(long long v) { return std::to_string(v); }

// Neighbours of v.
std::vector<int> neighbours(const PolyMesh& m, VH v) {
  std::vector<int> out;
  for (HH h : m.voh_range(v)) out.push_back(m.to_vertex_handle(h).idx());
  return out;
}

// After the surgery, before compaction: the merged vertex's star must still
// be a manifold disc of triangles and quads without repeated vertices.
void check_merged_star(const PolyMesh& m, VH v) {
  std::vector<int> seen;
  for (HH h : m.voh_range(v)) {
    const int to = m.to_vertex_handle(h).idx();
    if (std::find(seen.begin(), seen.end(), to) != seen.end())
      throw std::domain_error("contract_region: vertex " + s(v.idx()) + " would be joined twice to vertex " +
                              s(to) + " (not a manifold PAM)");
    seen.push_back(to);
    const FH f = m.face_handle(h);
    // On an open PAM (a branch before it is attached) a boundary half-edge
    // has no face: nothing to check there, and walking it would read before
    // the face array.
    if (!f.is_valid()) continue;
    int corners[5], n = 0;
    for (VH c : m.fv_range(f)) {
      if (n == 4 || std::find(corners, corners + n, c.idx()) != corners + n)
        throw std::domain_error("contract_region: face " + s(f.idx()) + " would repeat a vertex or grow past a quad");
      corners[n++] = c.idx();
    }
    if (n < 3) throw std::domain_error("contract_region: face " + s(f.idx()) + " would collapse");
  }
}

ContractResult contract_annular(Mesh& mesh, Journal* journal, const RegionWalk& w) {
  PolyMesh& m = mesh.poly();
  const std::size_t n = w.faces.size();
  std::vector<HH> r(n), t(n), T(n), spine(n);  // spine[k]: a_k -> b_k
  std::vector<VH> a(n), b(n);
  for (std::size_t k = 0; k < n; ++k) {
    r[k] = w.ribs[k];
    t[k] = m.next_halfedge_handle(m.next_halfedge_handle(r[k]));
    T[k] = m.opposite_halfedge_handle(t[k]);
    a[k] = m.from_vertex_handle(r[k]);
  }
  for (std::size_t k = 0; k < n; ++k) {
    spine[k] = m.next_halfedge_handle(r[(k + n - 1) % n]);
    b[k] = m.to_vertex_handle(spine[k]);
  }
  // Keep the side with the smallest vertex id.
  int min_a = INT32_MAX, min_b = INT32_MAX;
  for (std::size_t k = 0; k < n; ++k) {
    min_a = std::min(min_a, a[k].idx());
    min_b = std::min(min_b, b[k].idx());
  }
  if (min_b < min_a) {
    // Walk the same ring from side B: reverse roles by restarting at t's.
    RegionWalk flipped;
    flipped.polar = false;
    for (std::size_t k = n; k-- > 0;) {
      flipped.faces.push_back(w.faces[k]);
      flipped.ribs.push_back(t[k]);
    }
    return contract_annular(mesh, journal, flipped);
  }
  std::unordered_set<int> side_a, side_b;
  for (std::size_t k = 0; k < n; ++k) {
    side_a.insert(a[k].idx());
    side_b.insert(b[k].idx());
  }
  if (side_a.size() != n || side_b.size() != n)
    throw std::domain_error("contract_region: a side of the region passes a vertex twice; "
                            "merging its spines would pinch the surface");
  for (int v : side_a)
    if (side_b.count(v))
      throw std::domain_error("contract_region: both sides of the region are the same rib loop "
                              "(vertex " + s(v) + "); contracting it would collapse the loop");
  // No vertex may end up joined twice to the same neighbour.
  for (std::size_t k = 0; k < n; ++k) {
    const std::vector<int> na = neighbours(m, a[k]);
    for (int u : neighbours(m, b[k])) {
      if (u == a[k].idx() || side_b.count(u)) continue;  // the spine, or a rib that merges
      if (std::find(na.begin(), na.end(), u) != na.end())
        throw std::domain_error("contract_region: vertices " + s(a[k].idx()) + " and " +
                                s(b[k].idx()) + " share neighbour " + s(u) +
                                "; merging them would make a double edge (not a manifold PAM)");
    }
  }

  std::vector<VH> touched(a.begin(), a.end());
  touched.insert(touched.end(), b.begin(), b.end());
  LocalEdit edit(mesh, touched);
  ContractResult result;
  try {
    // Positions: each pair meets at its midpoint.
    for (std::size_t k = 0; k < n; ++k) m.set_point(a[k], 0.5 * (m.point(a[k]) + m.point(b[k])));
    // Incoming half-edges of b_k (outside the region) now end at a_k.
    std::unordered_set<int> dying_edges;
    for (std::size_t k = 0; k < n; ++k) {
      dying_edges.insert(m.edge_handle(t[k]).idx());
      dying_edges.insert(m.edge_handle(spine[k]).idx());
    }
    for (std::size_t k = 0; k < n; ++k)
      for (HH h : m.voh_range(b[k])) {
        const HH in = m.opposite_halfedge_handle(h);
        if (!dying_edges.count(m.edge_handle(in).idx())) m.set_vertex_handle(in, a[k]);
      }
    // r_k's slot replaces T_k in the face beyond side B.
    take_places(m, r, T);
    for (std::size_t k = 0; k < n; ++k) m.set_halfedge_handle(a[k], r[k]);
    for (std::size_t k = 0; k < n; ++k) check_merged_star(m, a[k]);
    std::vector<int> dead_v, dead_e(dying_edges.begin(), dying_edges.end()), dead_f;
    for (std::size_t k = 0; k < n; ++k) {
      dead_v.push_back(b[k].idx());
      dead_f.push_back(w.faces[k].idx());
    }
    result.renumbering = remove_unlinked(mesh, edit, dead_v, dead_e, dead_f);
  } catch (...) {
    edit.rollback();
    throw;
  }
  auto step = edit.finish("contract region");
  if (journal) journal->record(std::move(step));
  return result;
}

ContractResult contract_polar(Mesh& mesh, Journal* journal, const RegionWalk& w) {
  PolyMesh& m = mesh.poly();
  const std::size_t n = w.faces.size();
  // Fan triangle k: rib r_k (a_k -> a_k+1), spine a_k+1 -> p, spine p -> a_k.
  const VH p = m.to_vertex_handle(m.next_halfedge_handle(w.ribs[0]));
  std::vector<HH> R(n);
  std::vector<VH> a(n);
  OpenMesh::Vec3d centre(0, 0, 0);
  for (std::size_t k = 0; k < n; ++k) {
    a[k] = m.from_vertex_handle(w.ribs[k]);
    R[k] = m.opposite_halfedge_handle(w.ribs[k]);
    centre += m.point(a[k]);
    if (m.valence(a[k]) != 4)
      throw std::domain_error("contract_region: vertex " + s(a[k].idx()) +
                              " of the fan's rib loop has valence " + s(m.valence(a[k])) +
                              "; the loop is part of a junction, which contracting the fan "
                              "would break");
    if (m.valence(m.face_handle(R[k])) != 4)
      throw std::domain_error("contract_region: the region beyond the fan of pole " + s(p.idx()) +
                              " is not a ring of quads, so nothing would be left to become the "
                              "new fan");
  }
  centre /= double(n);
  // The ring beyond must not touch the pole already (its far loop's vertices
  // become the pole's neighbours and must be distinct).
  std::unordered_set<int> far;
  for (std::size_t k = 0; k < n; ++k) {
    const VH f = m.to_vertex_handle(m.next_halfedge_handle(R[k]));
    if (f == p || !far.insert(f.idx()).second)
      throw std::domain_error("contract_region: the loop beyond the fan of pole " + s(p.idx()) +
                              " repeats a vertex; the contracted fan would not be a manifold");
  }

  std::vector<VH> touched(a.begin(), a.end());
  touched.push_back(p);
  LocalEdit edit(mesh, touched);
  ContractResult result;
  try {
    m.set_point(p, 0.5 * (m.point(p) + centre));
    std::unordered_set<int> dying_edges;
    for (std::size_t k = 0; k < n; ++k) {
      dying_edges.insert(m.edge_handle(w.ribs[k]).idx());
      dying_edges.insert(m.edge_handle(m.next_halfedge_handle(w.ribs[k])).idx());
    }
    // Drop R_k from the quad beyond: prev(R_k) -> next(R_k), both now at p.
    std::vector<HH> rn(n), rp(n);
    for (std::size_t k = 0; k < n; ++k) {
      rn[k] = m.next_halfedge_handle(R[k]);
      rp[k] = m.prev_halfedge_handle(R[k]);
    }
    for (std::size_t k = 0; k < n; ++k)
      for (HH h : m.voh_range(a[k])) {
        const HH in = m.opposite_halfedge_handle(h);
        if (!dying_edges.count(m.edge_handle(in).idx())) m.set_vertex_handle(in, p);
      }
    for (std::size_t k = 0; k < n; ++k) {
      const FH q = m.face_handle(R[k]);
      m.set_next_halfedge_handle(rp[k], rn[k]);
      if (m.halfedge_handle(q) == R[k]) m.set_halfedge_handle(q, rn[k]);
    }
    m.set_halfedge_handle(p, rn[0]);
    check_merged_star(m, p);
    std::vector<int> dead_v, dead_e(dying_edges.begin(), dying_edges.end()), dead_f;
    for (std::size_t k = 0; k < n; ++k) {
      dead_v.push_back(a[k].idx());
      dead_f.push_back(w.faces[k].idx());
    }
    // The quads' new rib: the edge opposite the pole is already a rib.
    result.renumbering = remove_unlinked(mesh, edit, dead_v, dead_e, dead_f);
  } catch (...) {
    edit.rollback();
    throw;
  }
  auto step = edit.finish("contract region");
  if (journal) journal->record(std::move(step));
  return result;
}

}  // namespace

ContractResult contract_region(Mesh& mesh, Journal* journal, FH face) {
  if (!face.is_valid() || std::size_t(face.idx()) >= mesh.n_faces())
    throw std::invalid_argument("contract_region: face " + std::to_string(face.idx()) +
                                " out of range (" + std::to_string(mesh.n_faces()) + " faces)");
  const RegionWalk w = walk_region(mesh, face);
  if (w.faces.empty())
    throw std::domain_error("contract_region: the region of face " + std::to_string(face.idx()) +
                            " is not a closed ring of quads or fan of triangles");
  return w.polar ? contract_polar(mesh, journal, w) : contract_annular(mesh, journal, w);
}

}  // namespace pam
