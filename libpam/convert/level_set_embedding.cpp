// libpam/convert — level-set embedding with the half-open rule (§4, Figure 6).
#include "convert/level_set_embedding.h"

#include "mesh/union_find.h"

#include <algorithm>
#include <cmath>

namespace pam {

LevelSets embed_level_sets(const TriangleMesh& mesh, const TriangleTopology& topo, const Eigen::VectorXd& f,
                           std::vector<double> levels) {
  LevelSets ls;
  ls.levels = std::move(levels);
  const std::size_t nv = std::size_t(mesh.positions.rows()), nt = std::size_t(mesh.triangles.rows()),
                    ne = topo.n_edges();
  const auto& L = ls.levels;
  // Band of a vertex = number of levels c with c <= f(v): the vertex is
  // above every such level (the closed end of ]a, b]).
  ls.vertex_band.resize(nv);
  for (std::size_t v = 0; v < nv; ++v)
    ls.vertex_band[v] = std::uint32_t(std::upper_bound(L.begin(), L.end(), f[Eigen::Index(v)]) - L.begin());
  const auto& band = ls.vertex_band;

  // Cut points, grouped by edge in level order.
  std::vector<std::uint32_t> edge_base(ne + 1, 0);
  for (std::size_t e = 0; e < ne; ++e) {
    const std::uint32_t a = band[topo.edge_vertex[2 * e]], b = band[topo.edge_vertex[2 * e + 1]];
    edge_base[e + 1] = edge_base[e] + (a > b ? a - b : b - a);
  }
  const std::size_t nc = edge_base[ne];
  ls.cut_point.resize(nc);
  ls.cut_level.resize(nc);
  for (std::size_t e = 0; e < ne; ++e) {
    std::uint32_t u = topo.edge_vertex[2 * e], v = topo.edge_vertex[2 * e + 1];
    if (band[u] > band[v]) std::swap(u, v);
    const double fu = f[u], fv = f[v];
    const Eigen::Vector3d pu = mesh.positions.row(u), pv = mesh.positions.row(v);
    for (std::uint32_t i = band[u]; i < band[v]; ++i) {
      // fu < L[i] <= fv, so fv > fu. A level through v itself (t = 1) would
      // put the cut on the vertex; nudging it inside keeps the curve's
      // segments non-degenerate without changing its combinatorics.
      const double t = std::clamp((L[i] - fu) / (fv - fu), 1e-6, 1 - 1e-6);
      const std::uint32_t c = edge_base[e] + (i - band[u]);
      ls.cut_point[c] = (1 - t) * pu + t * pv;
      ls.cut_level[c] = i;
    }
  }
  auto cut_of = [&](std::uint32_t e, std::uint32_t level) {
    const std::uint32_t a = band[topo.edge_vertex[2 * e]], b = band[topo.edge_vertex[2 * e + 1]];
    return edge_base[e] + (level - std::min(a, b));
  };

  // Segments: in a triangle crossed by level i, the edge leaving the high
  // side (down edge, ccw) and the one entering it (up edge). Going from the
  // down edge's cut to the up edge's cut keeps the high side on the left.
  ls.cut_next.assign(nc, 0);
  ls.cut_triangle.assign(nc, 0);
  std::vector<std::uint32_t> tri_lo(nt), piece_base(nt + 1, 0);
  for (std::size_t t = 0; t < nt; ++t) {
    std::uint32_t lo = ~0u, hi = 0;
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t b = band[std::size_t(mesh.triangles(Eigen::Index(t), k))];
      lo = std::min(lo, b);
      hi = std::max(hi, b);
    }
    tri_lo[t] = lo;
    piece_base[t + 1] = piece_base[t] + (hi - lo + 1);
    for (std::uint32_t i = lo; i < hi; ++i) {
      std::uint32_t down = 0, up = 0;
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t x = band[std::size_t(mesh.triangles(Eigen::Index(t), k))],
                            y = band[std::size_t(mesh.triangles(Eigen::Index(t), (k + 1) % 3))];
        const bool xa = x > i, ya = y > i;
        if (xa == ya) continue;
        (xa ? down : up) = cut_of(topo.corner_edge[3 * t + k], i);
      }
      ls.cut_next[down] = up;
      ls.cut_triangle[down] = std::uint32_t(t);
    }
  }
  // Curves: the cycles of cut_next.
  ls.cut_curve.assign(nc, ~0u);
  for (std::uint32_t c = 0; c < nc; ++c) {
    if (ls.cut_curve[c] != ~0u) continue;
    const std::uint32_t id = std::uint32_t(ls.curve_first.size());
    std::uint32_t size = 0;
    for (std::uint32_t x = c; ls.cut_curve[x] == ~0u; x = ls.cut_next[x]) {
      ls.cut_curve[x] = id;
      ++size;
    }
    ls.curve_first.push_back(c);
    ls.curve_level.push_back(ls.cut_level[c]);
    ls.curve_size.push_back(size);
  }

  // Band components: pieces (triangle, band) joined across shared edges.
  // Inside one triangle a band's piece is convex, hence connected.
  const std::size_t np = piece_base[nt];
  UnionFind pieces(np);
  auto piece = [&](std::uint32_t t, std::uint32_t b) { return piece_base[t] + (b - tri_lo[t]); };
  for (std::size_t e = 0; e < ne; ++e) {
    const std::uint32_t a = band[topo.edge_vertex[2 * e]], b = band[topo.edge_vertex[2 * e + 1]];
    const std::uint32_t t0 = topo.edge_triangle[2 * e], t1 = topo.edge_triangle[2 * e + 1];
    for (std::uint32_t j = std::min(a, b); j <= std::max(a, b); ++j) pieces.unite(piece(t0, j), piece(t1, j));
  }
  std::uint32_t nb = 0;
  const std::vector<std::uint32_t> comp = pieces.take_dense_labels(nb);
  ls.bands.assign(nb, LevelBand{});
  for (std::size_t t = 0; t < nt; ++t)
    for (std::uint32_t p = piece_base[t]; p < piece_base[t + 1]; ++p) {
      ls.bands[comp[p]].index = tri_lo[t] + (p - piece_base[t]);
      ls.bands[comp[p]].euler += 1;  // faces
    }
  for (std::size_t e = 0; e < ne; ++e) {
    const std::uint32_t a = band[topo.edge_vertex[2 * e]], b = band[topo.edge_vertex[2 * e + 1]];
    for (std::uint32_t j = std::min(a, b); j <= std::max(a, b); ++j)
      ls.bands[comp[piece(topo.edge_triangle[2 * e], j)]].euler -= 1;  // edges
  }
  // Vertex stars, for the extremum test (ties broken by id: a symbolic
  // perturbation, so plateaus have one extremum, not many).
  std::vector<std::uint8_t> has_lower(nv, 0), has_higher(nv, 0);
  for (std::size_t e = 0; e < ne; ++e) {
    std::uint32_t u = topo.edge_vertex[2 * e], v = topo.edge_vertex[2 * e + 1];
    if (f[v] < f[u] || (f[v] == f[u] && v < u)) std::swap(u, v);  // u below v
    has_higher[u] = 1;
    has_lower[v] = 1;
  }
  std::vector<double> best(nb, -1);
  for (std::size_t v = 0; v < nv; ++v) {
    LevelBand& B = ls.bands[comp[piece(topo.vertex_triangle[v], band[v])]];
    B.euler += 1;  // vertices
    if (!has_lower[v] || !has_higher[v]) B.extrema += 1;
  }
  ls.curve_below.resize(ls.curve_first.size());
  ls.curve_above.resize(ls.curve_first.size());
  for (std::uint32_t c = 0; c < ls.curve_first.size(); ++c) {
    const std::uint32_t t = ls.cut_triangle[ls.curve_first[c]], i = ls.curve_level[c];
    ls.curve_below[c] = comp[piece(t, i)];
    ls.curve_above[c] = comp[piece(t, i + 1)];
    ls.bands[ls.curve_below[c]].curves.push_back(c);
    ls.bands[ls.curve_above[c]].curves.push_back(c);
  }
  // A disc's pole goes to the extremum it holds: the vertex farthest in f
  // from its boundary level.
  for (std::size_t v = 0; v < nv; ++v) {
    const std::uint32_t b = comp[piece(topo.vertex_triangle[v], band[v])];
    LevelBand& B = ls.bands[b];
    if (B.curves.empty()) continue;
    const double d = std::abs(f[Eigen::Index(v)] - L[ls.curve_level[B.curves[0]]]);
    if (d > best[b]) {
      best[b] = d;
      B.extremum = std::int64_t(v);
    }
  }
  ls.piece_base = std::move(piece_base);
  ls.triangle_low = std::move(tri_lo);
  ls.piece_band = comp;
  ls.edge_cut_base = std::move(edge_base);
  return ls;
}

}  // namespace pam
