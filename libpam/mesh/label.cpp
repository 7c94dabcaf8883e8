// libpam/mesh — rib/spine labelling (§3).
//
// Every quad of a PAM lies in a ring, so its opposite edges have one kind and
// its adjacent edges differ: a union-find with parity over edges captures all
// quad constraints at once. Every triangle lies in a fan, so it has one pole
// (its apex), two spines at the apex and a rib opposite; the edge a triangle
// shares with a quad is a rib (§3), which fixes the apex of that triangle and,
// through propagation across spines (same fan) and ribs (the next fan), of
// every triangle reachable from it. What remains unfixed is either a pure-quad
// part (two labellings, Figure 4a) or a pure-triangle part (one per choice of
// pole, Figure 4c): a seed edge decides, or we report the ambiguity.
#include "mesh/label.h"

#include <deque>
#include <string>
#include <unordered_map>
#include <unordered_set>

namespace pam {
namespace {

// Union-find over edges where each element stores its kind relative to its
// root (parity), and each root an absolute kind once known.
class ParityUnionFind {
 public:
  explicit ParityUnionFind(std::size_t n) : parent_(n), parity_(n, 0), value_(n, -1), rank_(n, 0) {
    for (std::size_t i = 0; i < n; ++i) parent_[i] = std::uint32_t(i);
  }
  // Root of x and the parity of x relative to it (path compression).
  std::pair<std::uint32_t, std::uint8_t> find(std::uint32_t x) {
    path_.clear();
    while (parent_[x] != x) {
      path_.push_back(x);
      x = parent_[x];
    }
    // From the node nearest the root outwards, make parities root-relative.
    std::uint8_t acc = 0;
    for (auto it = path_.rbegin(); it != path_.rend(); ++it) {
      acc ^= parity_[*it];
      parity_[*it] = acc;
      parent_[*it] = x;
    }
    return {x, path_.empty() ? std::uint8_t(0) : parity_[path_.front()]};
  }
  // Require kind(a) xor kind(b) == d. False on contradiction.
  bool unite(std::uint32_t a, std::uint32_t b, std::uint8_t d) {
    auto [ra, pa] = find(a);
    auto [rb, pb] = find(b);
    if (ra == rb) return (pa ^ pb) == d;
    if (rank_[ra] < rank_[rb]) std::swap(ra, rb);  // parity is symmetric in a, b
    if (rank_[ra] == rank_[rb]) ++rank_[ra];
    parent_[rb] = ra;
    parity_[rb] = std::uint8_t(pa ^ pb ^ d);
    if (value_[rb] >= 0) {
      const int v = value_[rb] ^ parity_[rb];
      if (value_[ra] >= 0 && value_[ra] != v) return false;
      value_[ra] = std::int8_t(v);
    }
    return true;
  }
  // Require kind(x) == k. False on contradiction.
  bool assign(std::uint32_t x, int k) {
    auto [r, p] = find(x);
    const int v = k ^ p;
    if (value_[r] >= 0) return value_[r] == v;
    value_[r] = std::int8_t(v);
    return true;
  }
  int get(std::uint32_t x) {
    auto [r, p] = find(x);
    return value_[r] < 0 ? -1 : (value_[r] ^ p);
  }

 private:
  std::vector<std::uint32_t> parent_;
  std::vector<std::uint8_t> parity_;
  std::vector<std::int8_t> value_;
  std::vector<std::uint8_t> rank_;
  std::vector<std::uint32_t> path_;
};

constexpr int kRib = int(EdgeKind::Rib);
constexpr int kSpine = int(EdgeKind::Spine);

class Labeller {
 public:
  Labeller(Mesh& mesh) : mesh_(mesh), m_(mesh.poly()), uf_(m_.n_edges()), apex_(m_.n_faces(), -1) {}

  LabelResult run(const LabelOptions& options) {
    if (!quad_constraints()) return fail_;
    if (!triangle_quad_edges()) return fail_;
    if (!propagate()) return fail_;
    // The seed goes in after what the mesh forces, so a contradicting seed is
    // reported as a bad seed rather than as a broken mesh.
    if (options.seed_a >= 0 || options.seed_b >= 0) {
      if (!seed(options)) return fail_;
    }
    if (!propagate()) return fail_;
    if (!resolve_triangle_components()) return fail_;
    return finish();
  }

 private:
  static std::uint32_t idx(EH e) { return std::uint32_t(e.idx()); }

  LabelResult not_pam(Rule rule, Element el, std::int64_t a, std::int64_t b, std::string msg) {
    fail_.status = LabelResult::Status::NotPam;
    fail_.violation = make_violation(rule, el, a, b, std::move(msg));
    return fail_;
  }

  // Quads: opposite edges alike, adjacent edges different (a ring's quads have
  // two ribs and two spines in alternation).
  bool quad_constraints() {
    for (FH f : m_.faces()) {
      if (m_.valence(f) != 4) continue;
      HH h0 = m_.halfedge_handle(f), h1 = m_.next_halfedge_handle(h0),
         h2 = m_.next_halfedge_handle(h1), h3 = m_.next_halfedge_handle(h2);
      const std::uint32_t e0 = idx(m_.edge_handle(h0)), e1 = idx(m_.edge_handle(h1)),
                          e2 = idx(m_.edge_handle(h2)), e3 = idx(m_.edge_handle(h3));
      if (!uf_.unite(e0, e2, 0) || !uf_.unite(e1, e3, 0) || !uf_.unite(e0, e1, 1)) {
        not_pam(Rule::QuadNotInRing, Element::Face, f.idx(), -1,
                "quad " + std::to_string(f.idx()) +
                    " cannot have alternating rib/spine edges together with its neighbours: "
                    "its quad strips do not close into rings (Definition 1 (i))");
        return false;
      }
    }
    return true;
  }

  VH opposite_vertex(HH h) const { return m_.to_vertex_handle(m_.next_halfedge_handle(h)); }

  bool set_apex(FH f, VH p) {
    int& a = apex_[f.idx()];
    if (a == p.idx()) return true;
    if (a >= 0) {
      not_pam(Rule::TriangleNotInFan, Element::Face, f.idx(), -1,
              "triangle " + std::to_string(f.idx()) + " would need two poles (vertices " +
                  std::to_string(a) + " and " + std::to_string(p.idx()) +
                  "): it is not in a single fan (Definition 1 (ii))");
      return false;
    }
    a = p.idx();
    queue_.push_back(f);
    return true;
  }

  // The edge shared by a quad and a triangle is a rib (§3), so the triangle's
  // apex is the vertex opposite it.
  bool triangle_quad_edges() {
    for (EH e : m_.edges()) {
      HH h0 = m_.halfedge_handle(e, 0), h1 = m_.halfedge_handle(e, 1);
      FH f0 = m_.face_handle(h0), f1 = m_.face_handle(h1);
      const unsigned n0 = m_.valence(f0), n1 = m_.valence(f1);
      if (n0 == n1) continue;
      if (!uf_.assign(idx(e), kRib)) {
        not_pam(Rule::QuadNotInRing, Element::Edge, e.idx(), -1,
                "edge " + std::to_string(e.idx()) +
                    " between a quad and a triangle must be a rib (§3), but the quad rings "
                    "through it make it a spine");
        return false;
      }
      HH tri = (n0 == 3) ? h0 : h1;
      if (!set_apex(m_.face_handle(tri), opposite_vertex(tri))) return false;
    }
    return true;
  }

  bool seed(const LabelOptions& o) {
    const std::int64_t nv = std::int64_t(m_.n_vertices());
    auto bad = [&](std::string msg) {
      fail_.status = LabelResult::Status::BadSeed;
      fail_.message = std::move(msg);
      return false;
    };
    if (o.seed_a < 0 || o.seed_b < 0 || o.seed_a >= nv || o.seed_b >= nv)
      return bad("seed vertices (" + std::to_string(o.seed_a) + ", " + std::to_string(o.seed_b) +
                 ") out of range for " + std::to_string(nv) + " vertices");
    if (o.seed_kind != EdgeKind::Rib && o.seed_kind != EdgeKind::Spine)
      return bad("seed kind must be rib or spine");
    HH h = m_.find_halfedge(VH(int(o.seed_a)), VH(int(o.seed_b)));
    if (!h.is_valid())
      return bad("seed vertices " + std::to_string(o.seed_a) + " and " + std::to_string(o.seed_b) +
                 " are not joined by an edge");
    EH e = m_.edge_handle(h);
    if (!uf_.assign(idx(e), int(o.seed_kind)))
      return bad("seed edge " + std::to_string(o.seed_a) + "-" + std::to_string(o.seed_b) +
                 " cannot be a " + (o.seed_kind == EdgeKind::Rib ? "rib" : "spine") +
                 ": the mesh forces the other kind");
    seed_edge_ = e;
    if (o.seed_kind == EdgeKind::Rib)
      for (HH hh : {h, m_.opposite_halfedge_handle(h)})
        if (m_.valence(m_.face_handle(hh)) == 3 &&
            !set_apex(m_.face_handle(hh), opposite_vertex(hh)))
          return false;
    return true;
  }

  // Fix the edges of triangles with known apex and spread the apex to the
  // neighbouring triangles: across a spine the same fan, across a rib the
  // fan on the other side.
  bool propagate() {
    while (!queue_.empty()) {
      FH f = queue_.front();
      queue_.pop_front();
      const VH p(apex_[f.idx()]);
      for (HH h : m_.fh_range(f)) {
        EH e = m_.edge_handle(h);
        const bool spine = m_.from_vertex_handle(h) == p || m_.to_vertex_handle(h) == p;
        if (!uf_.assign(idx(e), spine ? kSpine : kRib)) {
          const bool quad_side = m_.valence(m_.opposite_face_handle(h)) == 4;
          not_pam(quad_side ? Rule::QuadTriangleSpine : Rule::TriangleNotInFan, Element::Edge,
                  e.idx(), f.idx(),
                  "edge " + std::to_string(e.idx()) + " of triangle " + std::to_string(f.idx()) +
                      " would have to be both rib and spine" +
                      (quad_side ? ": the edge shared by a quad and a triangle must be a rib (§3)"
                                 : ": the triangles around it do not form fans (Definition 1 (ii))"));
          return false;
        }
        HH o = m_.opposite_halfedge_handle(h);
        FH g = m_.face_handle(o);
        if (m_.valence(g) != 3) continue;
        if (!set_apex(g, spine ? p : opposite_vertex(o))) return false;
      }
    }
    return true;
  }

  // Pure-triangle components (no quad touches them): try each vertex of one
  // triangle as its pole and keep the only consistent choice.
  bool resolve_triangle_components() {
    for (FH f : m_.faces()) {
      if (m_.valence(f) != 3 || apex_[f.idx()] >= 0) continue;
      std::vector<VH> candidates;
      for (VH v : m_.fv_range(f)) candidates.push_back(v);
      int good = 0;
      VH chosen;
      for (VH c : candidates)
        if (trial(f, c)) {
          ++good;
          chosen = c;
        }
      if (good == 0) {
        not_pam(Rule::TriangleNotInFan, Element::Face, f.idx(), -1,
                "no choice of pole makes triangle " + std::to_string(f.idx()) +
                    " and its neighbours fans (Definition 1 (ii))");
        return false;
      }
      if (good > 1) {
        fail_.status = LabelResult::Status::Ambiguous;
        fail_.message = "the triangles around face " + std::to_string(f.idx()) + " can be fans in " +
                        std::to_string(good) +
                        " ways (any of its vertices can be a pole, Figure 4c); "
                        "give a seed rib edge";
        return false;
      }
      if (!set_apex(f, chosen) || !propagate()) return false;
    }
    return true;
  }

  // Propagate apex c from triangle f on scratch state; true if consistent with
  // everything known (including the seed) and no pole touches a rib.
  bool trial(FH f0, VH c) {
    std::unordered_map<int, int> apex, ekind;
    std::deque<std::pair<FH, VH>> q{{f0, c}};
    apex[f0.idx()] = c.idx();
    bool ok = true;
    while (ok && !q.empty()) {
      auto [f, p] = q.front();
      q.pop_front();
      for (HH h : m_.fh_range(f)) {
        EH e = m_.edge_handle(h);
        const bool spine = m_.from_vertex_handle(h) == p || m_.to_vertex_handle(h) == p;
        const int k = spine ? kSpine : kRib;
        auto [it, fresh] = ekind.emplace(e.idx(), k);
        if (!fresh && it->second != k) ok = false;
        const int known = uf_.get(idx(e));
        if (known >= 0 && known != k) ok = false;
        HH o = m_.opposite_halfedge_handle(h);
        FH g = m_.face_handle(o);
        if (m_.valence(g) != 3) {
          ok = false;  // a quad neighbour would have fixed this component
          continue;
        }
        const int want = spine ? p.idx() : opposite_vertex(o).idx();
        auto [ga, gfresh] = apex.emplace(g.idx(), want);
        if (gfresh) q.emplace_back(g, VH(want));
        else if (ga->second != want) ok = false;
      }
    }
    if (!ok) return false;
    // Only spines at a pole (§3).
    std::unordered_set<int> poles;
    for (auto [fa, pa] : apex) poles.insert(pa);
    for (auto [e, k] : ekind) {
      if (k != kRib) continue;
      HH h = m_.halfedge_handle(EH(e), 0);
      if (poles.count(m_.from_vertex_handle(h).idx()) || poles.count(m_.to_vertex_handle(h).idx()))
        return false;
    }
    return true;
  }

  LabelResult finish() {
    EdgeKind* kinds = mesh_.kinds_data();
    for (EH e : m_.edges()) {
      const int k = uf_.get(idx(e));
      if (k < 0) {
        HH h = m_.halfedge_handle(e, 0);
        LabelResult r;
        r.status = LabelResult::Status::Ambiguous;
        r.message = "the quads around edge " + std::to_string(e.idx()) + " (vertices " +
                    std::to_string(m_.from_vertex_handle(h).idx()) + "-" +
                    std::to_string(m_.to_vertex_handle(h).idx()) +
                    ") admit two labellings (ribs and spines can be swapped, Figure 4a); "
                    "give a seed edge and its kind";
        return r;
      }
      kinds[e.idx()] = EdgeKind(k);
    }
    mesh_.topology_changed();
    return {};
  }

  Mesh& mesh_;
  PolyMesh& m_;
  ParityUnionFind uf_;
  std::vector<int> apex_;
  std::deque<FH> queue_;
  EH seed_edge_;
  LabelResult fail_;
};

}  // namespace

LabelResult label(Mesh& mesh, const LabelOptions& options) {
  return Labeller(mesh).run(options);
}

}  // namespace pam
