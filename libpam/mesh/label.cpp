// libpam/mesh — rib/spine labelling (§3).
//
// Every quad of a PAM lies in a ring, so its opposite edges have one kind and
// its adjacent edges differ. Every triangle lies in a fan, so it has one pole
// (its apex), spines at the apex and a rib opposite; the edge a triangle
// shares with a quad is a rib (§3). Labelling is a breadth-first propagation
// of these constraints over edges, started from the quad/triangle edges and
// the seed: O(E), each edge settled once, every contradiction reported where
// it appears. What no constraint reaches is either a pure-quad part (two
// labellings, Figure 4a) or a pure-triangle part (one per choice of pole,
// Figure 4c): a seed decides, or we report the ambiguity.
#include "mesh/label.h"

#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

namespace pam {
namespace {

constexpr std::int8_t kUnknown = -1;
constexpr std::int8_t kRib = std::int8_t(EdgeKind::Rib);
constexpr std::int8_t kSpine = std::int8_t(EdgeKind::Spine);

std::string s(long long v) { return std::to_string(v); }

class Labeller {
 public:
  explicit Labeller(Mesh& mesh)
      : mesh_(mesh),
        m_(mesh.poly()),
        lab_(m_.n_edges(), kUnknown),
        apex_(m_.n_faces(), -1),
        deg_(m_.n_faces()) {
    // Face degrees once, so no pass below circulates a face to count.
    for (FH f : m_.faces()) {
      unsigned n = 0;
      HH h0 = m_.halfedge_handle(f), h = h0;
      do {
        ++n;
        h = m_.next_halfedge_handle(h);
      } while (h != h0 && n < 5);
      deg_[f.idx()] = std::uint8_t(n);
    }
    queue_.reserve(m_.n_edges());
  }

  LabelResult run(const LabelOptions& options) {
    // 1. Quad/triangle edges are ribs.
    for (EH e : m_.edges()) {
      HH h0 = m_.halfedge_handle(e, 0), h1 = m_.halfedge_handle(e, 1);
      const unsigned n0 = deg(m_.face_handle(h0)), n1 = deg(m_.face_handle(h1));
      if (n0 == 0 || n1 == 0) {
        // A boundary edge of an open PAM (§3.1): only rib loops may be open.
        if (!set(e.idx(), kRib, [&](int) { return false; })) return fail_;
        continue;
      }
      if (n0 == n1) continue;
      HH tri = n0 == 3 ? h0 : h1;
      if (!set_apex(m_.face_handle(tri), opposite_vertex(tri))) return fail_;
    }
    if (!propagate()) return fail_;
    // 2. The seed goes in after what the mesh forces, so a contradicting seed
    // is reported as a bad seed rather than as a broken mesh.
    if (options.seed_a >= 0 || options.seed_b >= 0) {
      if (!seed(options) || !propagate()) return fail_;
    }
    // 3. Pure-triangle parts: the only consistent choice of pole, if unique.
    if (!resolve_triangle_parts()) return fail_;
    // 4. Pure-quad parts left unlabelled: contradictory or ambiguous.
    return finish();
  }

 private:
  unsigned deg(FH f) const { return f.is_valid() ? deg_[f.idx()] & kDegree : 0; }
  // deg_ holds the degree in its low bits and, once a quad's four edges have
  // been settled from one of them, kSettled: its other edges then have
  // nothing left to check there.
  static constexpr std::uint8_t kDegree = 0x7F, kSettled = 0x80;
  VH opposite_vertex(HH h) const { return m_.to_vertex_handle(m_.next_halfedge_handle(h)); }
  static int eid(HH h) { return h.idx() >> 1; }

  bool not_pam(Rule rule, Element el, std::int64_t a, std::int64_t b, std::string msg) {
    fail_.status = LabelResult::Status::NotPam;
    fail_.violation = make_violation(rule, el, a, b, std::move(msg));
    return false;
  }

  // Give edge e kind k; false (with `why` as the violation) on contradiction.
  template <class Why>
  bool set(int e, std::int8_t k, Why&& why) {
    std::int8_t& l = lab_[e];
    if (l == k) return true;
    if (l != kUnknown) return why(e);
    l = k;
    queue_.push_back(e);
    return true;
  }

  bool set_apex(FH f, VH p) {
    int& a = apex_[f.idx()];
    if (a == p.idx()) return true;
    if (a >= 0)
      return not_pam(Rule::TriangleNotInFan, Element::Face, f.idx(), -1,
                     "triangle " + s(f.idx()) + " would need two poles (vertices " + s(a) +
                         " and " + s(p.idx()) + "): it is not in a single fan (Definition 1 (ii))");
    a = p.idx();
    HH h = m_.halfedge_handle(f);
    for (int i = 0; i < 3; ++i, h = m_.next_halfedge_handle(h)) {
      const bool spine = m_.from_vertex_handle(h) == p || m_.to_vertex_handle(h) == p;
      const bool quad_side = deg(m_.opposite_face_handle(h)) == 4;
      if (!set(eid(h), spine ? kSpine : kRib, [&](int e) {
            return not_pam(quad_side && spine ? Rule::QuadTriangleSpine : Rule::TriangleNotInFan,
                           Element::Face, f.idx(), e,
                           "edge " + s(e) + " of triangle " + s(f.idx()) +
                               " would have to be both rib and spine" +
                               (quad_side && spine
                                    ? ": the edge shared by a quad and a triangle must be a rib (§3)"
                                    : ": the triangles around it do not form fans (Definition 1 (ii))"));
          }))
        return false;
      // Across a spine lies the same fan.
      if (spine) {
        FH g = m_.opposite_face_handle(h);
        if (deg(g) == 3 && !set_apex(g, p)) return false;
      }
    }
    return true;
  }

  // Spread labels: through quads (opposite alike, adjacent different) and
  // into triangles (a rib fixes the triangle's apex opposite it).
  bool propagate() {
    while (head_ < queue_.size()) {
      const int e = queue_[head_++];
      const std::int8_t k = lab_[e];
      for (int side = 0; side < 2; ++side) {
        HH h(2 * e + side);
        FH f = m_.face_handle(h);
        const unsigned n = deg(f);
        if (n == 4) {
          if (deg_[f.idx()] & kSettled) continue;
          deg_[f.idx()] |= kSettled;
          HH h1 = m_.next_halfedge_handle(h), h2 = m_.next_halfedge_handle(h1),
             h3 = m_.next_halfedge_handle(h2);
          auto why = [&](int) {
            return not_pam(Rule::QuadNotInRing, Element::Face, f.idx(), -1,
                           "quad " + s(f.idx()) +
                               " cannot alternate rib and spine edges consistently with its "
                               "neighbours: its quads do not close into rings (Definition 1 (i))");
          };
          if (!set(eid(h2), k, why) || !set(eid(h1), std::int8_t(1 - k), why) ||
              !set(eid(h3), std::int8_t(1 - k), why))
            return false;
        } else if (n == 3 && k == kRib && apex_[f.idx()] < 0) {
          if (!set_apex(f, opposite_vertex(h))) return false;
        }
      }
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
      return bad("seed vertices (" + s(o.seed_a) + ", " + s(o.seed_b) + ") out of range for " +
                 s(nv) + " vertices");
    if (o.seed_kind != EdgeKind::Rib && o.seed_kind != EdgeKind::Spine)
      return bad("seed kind must be rib or spine");
    HH h = m_.find_halfedge(VH(int(o.seed_a)), VH(int(o.seed_b)));
    if (!h.is_valid())
      return bad("seed vertices " + s(o.seed_a) + " and " + s(o.seed_b) + " are not joined by an edge");
    const std::int8_t k = std::int8_t(o.seed_kind);
    if (lab_[eid(h)] != kUnknown && lab_[eid(h)] != k)
      return bad("seed edge " + s(o.seed_a) + "-" + s(o.seed_b) + " cannot be a " +
                 (k == kRib ? "rib" : "spine") + ": the mesh forces the other kind");
    seed_edge_ = eid(h);
    return set(eid(h), k, [](int) { return false; });
  }

  bool resolve_triangle_parts() {
    for (FH f : m_.faces()) {
      if (deg(f) != 3 || apex_[f.idx()] >= 0) continue;
      int good = 0;
      VH chosen;
      for (VH c : m_.fv_range(f))
        if (trial(f, c)) {
          ++good;
          chosen = c;
        }
      if (good == 0)
        return not_pam(Rule::TriangleNotInFan, Element::Face, f.idx(), -1,
                       "no choice of pole makes triangle " + s(f.idx()) +
                           " and its neighbours fans (Definition 1 (ii))");
      if (good > 1) {
        fail_.status = LabelResult::Status::Ambiguous;
        fail_.message = "the triangles around face " + s(f.idx()) + " can be fans in " + s(good) +
                        " ways (any of their vertices can be a pole, Figure 4c); "
                        "give a seed rib edge";
        return false;
      }
      if (!set_apex(f, chosen) || !propagate()) return false;
    }
    return true;
  }

  // Would apex c for triangle f0 label its (quad-free) part consistently with
  // what is known, including the seed, with only spines at poles?
  bool trial(FH f0, VH c) {
    std::unordered_map<int, int> apex, kind;
    std::vector<std::pair<FH, VH>> stack{{f0, c}};
    apex[f0.idx()] = c.idx();
    while (!stack.empty()) {
      auto [f, p] = stack.back();
      stack.pop_back();
      HH h = m_.halfedge_handle(f);
      for (int i = 0; i < 3; ++i, h = m_.next_halfedge_handle(h)) {
        const bool spine = m_.from_vertex_handle(h) == p || m_.to_vertex_handle(h) == p;
        const int k = spine ? kSpine : kRib;
        auto [it, fresh] = kind.emplace(eid(h), k);
        if ((!fresh && it->second != k) || (lab_[eid(h)] != kUnknown && lab_[eid(h)] != k))
          return false;
        HH o = m_.opposite_halfedge_handle(h);
        FH g = m_.face_handle(o);
        if (deg(g) != 3) return false;  // a quad would have fixed this part
        const int want = spine ? p.idx() : opposite_vertex(o).idx();
        auto [ga, gfresh] = apex.emplace(g.idx(), want);
        if (gfresh) stack.emplace_back(g, VH(want));
        else if (ga->second != want) return false;
      }
    }
    std::unordered_set<int> poles;
    for (auto [f, p] : apex) poles.insert(p);
    for (auto [e, k] : kind) {
      if (k != kRib) continue;
      HH h(2 * e);
      if (poles.count(m_.from_vertex_handle(h).idx()) || poles.count(m_.to_vertex_handle(h).idx()))
        return false;  // only spines at a pole (§3)
    }
    return true;
  }

  LabelResult finish() {
    for (EH e : m_.edges()) {
      if (lab_[e.idx()] != kUnknown) continue;
      // A pure-quad part: try one labelling. A contradiction means its quads
      // cannot form rings; success means the swapped labelling works too.
      if (!set(e.idx(), kRib, [](int) { return false; }) || !propagate()) return fail_;
      HH h = m_.halfedge_handle(e, 0);
      LabelResult r;
      r.status = LabelResult::Status::Ambiguous;
      r.message = "the quads around edge " + s(e.idx()) + " (vertices " +
                  s(m_.from_vertex_handle(h).idx()) + "-" + s(m_.to_vertex_handle(h).idx()) +
                  ") admit two labellings (ribs and spines can be swapped, Figure 4a); "
                  "give a seed edge and its kind";
      return r;
    }
    EdgeKind* kinds = mesh_.kinds_data();
    for (std::size_t e = 0; e < lab_.size(); ++e) kinds[e] = EdgeKind(lab_[e]);
    mesh_.topology_changed();
    return {};
  }

  Mesh& mesh_;
  PolyMesh& m_;
  std::vector<std::int8_t> lab_;
  std::vector<int> apex_;
  std::vector<std::uint8_t> deg_;
  std::vector<int> queue_;
  std::size_t head_ = 0;
  int seed_edge_ = -1;
  LabelResult fail_;
};

}  // namespace

LabelResult label(Mesh& mesh, const LabelOptions& options) { return Labeller(mesh).run(options); }

}  // namespace pam
