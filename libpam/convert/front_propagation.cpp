// libpam/convert — the marching front's outcome: counts, samples, rib vertices (§4, Figure 7).
#include "convert/front_propagation.h"

#include "mesh/union_find.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <string>

namespace pam {
namespace {

// One level curve as a closed polyline parametrised by arc length.
struct Polyline {
  std::vector<Eigen::Vector3d> p;
  std::vector<std::uint32_t> tri;  // triangle of segment k (p[k] -> p[k+1])
  std::vector<double> s;           // s[k] = arc length at p[k]; s[size] = total
  double length() const { return s.back(); }
  std::size_t size() const { return p.size(); }

  double wrap(double u) const {
    const double L = length();
    u = std::fmod(u, L);
    return u < 0 ? u + L : u;
  }
  // Point at arc length u (any real; taken modulo the length) and its triangle.
  Eigen::Vector3d at(double u, std::uint32_t* triangle = nullptr) const {
    u = wrap(u);
    std::size_t k = std::size_t(std::upper_bound(s.begin(), s.end(), u) - s.begin());
    k = std::min(std::max<std::size_t>(k, 1), p.size()) - 1;
    const double seg = s[k + 1] - s[k];
    const double t = seg > 0 ? (u - s[k]) / seg : 0;
    if (triangle) *triangle = tri[k];
    return (1 - t) * p[k] + t * p[(k + 1) % p.size()];
  }
  // Arc length of the point of the curve closest to q. O(size).
  double closest(const Eigen::Vector3d& q) const {
    double best = std::numeric_limits<double>::infinity(), u = 0;
    for (std::size_t k = 0; k < p.size(); ++k) {
      const Eigen::Vector3d a = p[k], d = p[(k + 1) % p.size()] - a;
      const double dd = d.squaredNorm();
      const double t = dd > 0 ? std::clamp((q - a).dot(d) / dd, 0.0, 1.0) : 0.0;
      const double dist = (a + t * d - q).squaredNorm();
      if (dist < best) {
        best = dist;
        u = s[k] + t * (s[k + 1] - s[k]);
      }
    }
    return u;
  }
};

Polyline trace(const LevelSets& ls, std::uint32_t c) {
  Polyline pl;
  const std::uint32_t m = ls.curve_size[c];
  pl.p.reserve(m);
  pl.tri.reserve(m);
  pl.s.reserve(m + 1);
  pl.s.push_back(0);
  std::uint32_t x = ls.curve_first[c];
  for (std::uint32_t k = 0; k < m; ++k, x = ls.cut_next[x]) {
    pl.p.push_back(ls.cut_point[x]);
    pl.tri.push_back(ls.cut_triangle[x]);
    pl.s.push_back(pl.s.back() + (ls.cut_point[ls.cut_next[x]] - ls.cut_point[x]).norm());
  }
  return pl;
}

[[noreturn]] void fail(const std::string& message) { throw ConvertError(ConvertErrorKind::Failed, message); }

}  // namespace

Front propagate_front(const LevelSets& ls, const FrontOptions& options) {
  const std::uint32_t ncurves = std::uint32_t(ls.curve_first.size()), nbands = std::uint32_t(ls.bands.size());
  if (!(options.target_edge > 0)) throw ConvertError(ConvertErrorKind::InvalidArgument, "the target edge length must be positive");
  std::vector<Polyline> curve(ncurves);
  for (std::uint32_t c = 0; c < ncurves; ++c) curve[c] = trace(ls, c);
  // +1 when the band lies on the curve's high side (the curve then runs
  // with the band on its left), -1 otherwise.
  auto dir = [&](std::uint32_t c, std::uint32_t band) { return ls.curve_above[c] == band ? 1 : -1; };
  auto side = [&](std::uint32_t c, std::uint32_t band) { return ls.curve_above[c] == band ? 1 : 0; };

  // --- Counts: one per Reeb-graph arc (chain of cylinders). ---
  UnionFind chains(ncurves);
  for (const LevelBand& b : ls.bands)
    if (b.is_cylinder()) chains.unite(b.curves[0], b.curves[1]);
  std::uint32_t narcs = 0;
  const std::vector<std::uint32_t> arc = chains.take_dense_labels(narcs);
  std::vector<double> arc_sum(narcs, 0), arc_max(narcs, 0);
  std::vector<std::uint32_t> arc_n(narcs, 0);
  for (std::uint32_t c = 0; c < ncurves; ++c) {
    arc_sum[arc[c]] += curve[c].length();
    arc_max[arc[c]] = std::max(arc_max[arc[c]], curve[c].length());
    arc_n[arc[c]] += 1;
  }
  auto even_count = [&](double length) {
    const double n = std::round(length / (2 * options.target_edge)) * 2;
    return std::uint32_t(std::clamp(n, 4.0, 1e7));
  };
  std::vector<std::uint32_t> n(narcs);
  std::uint32_t uniform = 4;
  for (std::uint32_t a = 0; a < narcs; ++a) {
    // Between the mean and the widest section: a tapering branch keeps the
    // resolution of its thick end.
    n[a] = even_count(0.5 * (arc_sum[a] / arc_n[a] + arc_max[a]));
    uniform = std::max(uniform, n[a]);
  }
  if (!options.adaptive) std::fill(n.begin(), n.end(), uniform);
  // At a saddle the three counts split into the theta loop's three paths
  // p = (n_i + n_j - n_k) / 2 >= 1: raise the smaller branches until every
  // pair of pants admits it (counts only grow, so this settles).
  std::vector<std::uint32_t> pants;
  for (std::uint32_t b = 0; b < nbands; ++b)
    if (ls.bands[b].is_pants()) pants.push_back(b);
  for (int round = 0;; ++round) {
    if (round > 10000) fail("the sample counts at the saddles could not be made consistent");
    bool changed = false;
    for (std::uint32_t b : pants) {
      std::array<std::uint32_t, 3> a{arc[ls.bands[b].curves[0]], arc[ls.bands[b].curves[1]], arc[ls.bands[b].curves[2]]};
      std::sort(a.begin(), a.end(), [&](std::uint32_t x, std::uint32_t y) { return n[x] < n[y]; });
      if (n[a[2]] + 2 <= n[a[0]] + n[a[1]]) continue;
      const std::uint32_t need = n[a[2]] + 2 - n[a[1]];  // n[a0] must reach this (even)
      if (a[0] == a[2]) continue;  // cannot happen: n[a0] == n[a2] satisfies the bound
      n[a[0]] = std::max(n[a[0]], need + (need & 1u));
      changed = true;
    }
    if (!changed) break;
  }

  Front fr;
  fr.count.resize(ncurves);
  fr.sample_base.resize(ncurves + 1, 0);
  for (std::uint32_t c = 0; c < ncurves; ++c) {
    fr.count[c] = n[arc[c]];
    fr.sample_base[c + 1] = fr.sample_base[c] + fr.count[c];
  }
  auto spacing = [&](std::uint32_t c) { return curve[c].length() / fr.count[c]; };

  // --- Placement: the phase of every curve (arc length of sample 0). ---
  std::vector<double> phase(ncurves, 0);
  std::vector<std::uint8_t> fixed(ncurves, 0);
  struct PantsLayout {
    std::uint32_t x, y, z;
    std::uint32_t pxy, pxz, pyz;
    std::uint32_t j1[3];  // gap at the first junction on x, y, z
    std::uint32_t band;
  };
  std::vector<PantsLayout> layouts;
  auto gap_near = [&](std::uint32_t c, double u) {
    const double g = std::round((curve[c].wrap(u - phase[c])) / spacing(c) + 0.5);
    return std::uint32_t(std::int64_t(g) % fr.count[c]);
  };
  for (std::uint32_t b : pants) {
    const LevelBand& B = ls.bands[b];
    PantsLayout P{};
    // Y and Z: the two curves on one level (the saddle joins them); X the third.
    const auto& c = B.curves;
    if (ls.curve_level[c[0]] == ls.curve_level[c[1]]) P = {c[2], c[0], c[1], 0, 0, 0, {}, b};
    else if (ls.curve_level[c[0]] == ls.curve_level[c[2]]) P = {c[1], c[0], c[2], 0, 0, 0, {}, b};
    else P = {c[0], c[1], c[2], 0, 0, 0, {}, b};
    const std::uint32_t nx = fr.count[P.x], ny = fr.count[P.y], nz = fr.count[P.z];
    P.pxy = (nx + ny - nz) / 2;
    P.pxz = (nx + nz - ny) / 2;
    P.pyz = (ny + nz - nx) / 2;
    if (P.pxy < 1 || P.pxz < 1 || P.pyz < 1) fail("inconsistent counts at a saddle");
    // The Y-Z path of the theta loop crosses the saddle where Y and Z come
    // closest; the junctions sit at its two ends.
    const Polyline &Y = curve[P.y], &Z = curve[P.z], &X = curve[P.x];
    const std::size_t sy = std::max<std::size_t>(1, Y.size() / 1500), sz = std::max<std::size_t>(1, Z.size() / 1500);
    double best = std::numeric_limits<double>::infinity();
    std::size_t by = 0, bz = 0;
    for (std::size_t i = 0; i < Y.size(); i += sy)
      for (std::size_t j = 0; j < Z.size(); j += sz)
        if (const double d = (Y.p[i] - Z.p[j]).squaredNorm(); d < best) best = d, by = i, bz = j;
    if (sy > 1 || sz > 1) {
      const std::size_t iy = by, iz = bz;
      for (std::size_t di = 0; di <= 2 * sy; ++di)
        for (std::size_t dj = 0; dj <= 2 * sz; ++dj) {
          const std::size_t i = (iy + Y.size() + di - sy) % Y.size(), j = (iz + Z.size() + dj - sz) % Z.size();
          if (const double d = (Y.p[i] - Z.p[j]).squaredNorm(); d < best) best = d, by = i, bz = j;
        }
    }
    const int dx = dir(P.x, b), dy = dir(P.y, b), dz = dir(P.z, b);
    const double j1y = Y.s[by] - dy * 0.5 * P.pyz * Y.length() / ny;
    const double j1z = Z.s[bz] + dz * 0.5 * P.pyz * Z.length() / nz;
    const double j2y = j1y + dy * P.pyz * Y.length() / ny, j2z = j1z - dz * P.pyz * Z.length() / nz;
    const Eigen::Vector3d J1 = 0.5 * (Y.at(j1y) + Z.at(j1z)), J2 = 0.5 * (Y.at(j2y) + Z.at(j2z));
    // X: the phase that puts its two junction gaps nearest J1 and J2.
    double j1x = 0, bestx = std::numeric_limits<double>::infinity();
    const double step_xy = dx * double(P.pxy) * X.length() / nx;
    for (std::size_t k = 0; k < X.size(); ++k) {
      const double cost = (X.p[k] - J1).squaredNorm() + (X.at(X.s[k] + step_xy) - J2).squaredNorm();
      if (cost < bestx) bestx = cost, j1x = X.s[k];
    }
    const double want[3] = {j1x, j1y, j1z};
    const std::uint32_t who[3] = {P.x, P.y, P.z};
    for (int i = 0; i < 3; ++i) {
      const std::uint32_t cv = who[i];
      if (!fixed[cv]) {
        phase[cv] = curve[cv].wrap(want[i] + 0.5 * spacing(cv));
        fixed[cv] = 1;
      }
      P.j1[i] = gap_near(cv, want[i]);
    }
    layouts.push_back(P);
  }
  // Cylinders carry phases outward from fixed curves (the front), so
  // consecutive rib loops line up without twist; chains with no saddle start
  // anywhere.
  std::vector<std::vector<std::uint32_t>> curve_bands(ncurves);
  for (std::uint32_t b = 0; b < nbands; ++b)
    if (ls.bands[b].is_cylinder())
      for (std::uint32_t c : ls.bands[b].curves) curve_bands[c].push_back(b);
  std::vector<std::int8_t> aligned(nbands, 0);  // phase of the second curve derived from the first
  std::deque<std::uint32_t> queue;
  for (std::uint32_t c = 0; c < ncurves; ++c)
    if (fixed[c]) queue.push_back(c);
  for (std::uint32_t start = 0;; ++start) {
    while (!queue.empty()) {
      const std::uint32_t x = queue.front();
      queue.pop_front();
      for (std::uint32_t b : curve_bands[x]) {
        const auto& cs = ls.bands[b].curves;
        const std::uint32_t y = cs[0] == x ? cs[1] : cs[0];
        if (fixed[y]) continue;
        // Gap 0 of y opposite gap 0 of x.
        const Eigen::Vector3d g0 = curve[x].at(phase[x] - 0.5 * spacing(x));
        phase[y] = curve[y].wrap(curve[y].closest(g0) + 0.5 * spacing(y));
        fixed[y] = 1;
        aligned[b] = 1;
        queue.push_back(y);
      }
    }
    while (start < ncurves && fixed[start]) ++start;
    if (start >= ncurves) break;
    fixed[start] = 1;
    queue.push_back(start);
  }

  // --- Samples. ---
  fr.sample_point.resize(fr.sample_base[ncurves]);
  fr.sample_triangle.resize(fr.sample_base[ncurves]);
  for (std::uint32_t c = 0; c < ncurves; ++c)
    for (std::uint32_t k = 0; k < fr.count[c]; ++k)
      fr.sample_point[fr.sample_base[c] + k] =
          curve[c].at(phase[c] + k * spacing(c), &fr.sample_triangle[fr.sample_base[c] + k]);

  // --- Rib vertices (faces of the pre-dual mesh). ---
  for (int s = 0; s < 2; ++s) fr.gap_vertex[s].assign(fr.sample_base[ncurves], ~0u);
  fr.rib_begin.push_back(0);
  auto add_rib = [&](std::int64_t pole, std::initializer_list<CurveGap> gaps, std::uint32_t band) {
    const std::uint32_t r = std::uint32_t(fr.rib_pole.size());
    fr.rib_pole.push_back(pole);
    for (const CurveGap& g : gaps) {
      fr.rib_gaps.push_back(g);
      fr.gap_vertex[side(g.curve, band)][fr.sample_base[g.curve] + g.gap] = r;
    }
    fr.rib_begin.push_back(std::uint32_t(fr.rib_gaps.size()));
    return r;
  };
  auto gap_point = [&](std::uint32_t c, std::uint32_t g) { return curve[c].at(phase[c] + (double(g) - 0.5) * spacing(c)); };
  for (std::uint32_t b = 0; b < nbands; ++b) {
    const LevelBand& B = ls.bands[b];
    if (B.is_disc()) {
      const std::uint32_t c = B.curves[0];
      const std::uint32_t r = add_rib(B.extremum, {}, b);
      for (std::uint32_t g = 0; g < fr.count[c]; ++g) fr.gap_vertex[side(c, b)][fr.sample_base[c] + g] = r;
    } else if (B.is_cylinder()) {
      const std::uint32_t x = B.curves[0], y = B.curves[1], m = fr.count[x];
      // Seen from the band both curves run with it on their left, so they
      // are antiparallel there: gap g of x faces gap sigma*g + shift of y.
      const int sigma = -dir(x, b) * dir(y, b);
      std::uint32_t shift = 0;
      if (!aligned[b]) {
        std::vector<Eigen::Vector3d> gx(m), gy(m);
        for (std::uint32_t g = 0; g < m; ++g) gx[g] = gap_point(x, g), gy[g] = gap_point(y, g);
        const std::uint32_t stride = std::max<std::uint32_t>(1, m / 32);
        double best = std::numeric_limits<double>::infinity();
        for (std::uint32_t s = 0; s < m; ++s) {
          double cost = 0;
          for (std::uint32_t g = 0; g < m; g += stride)
            cost += (gx[g] - gy[(std::int64_t(m) * 2 + sigma * std::int64_t(g) + s) % m]).squaredNorm();
          if (cost < best) best = cost, shift = s;
        }
      }
      for (std::uint32_t g = 0; g < m; ++g)
        add_rib(-1, {{x, g}, {y, std::uint32_t((std::int64_t(m) * 2 + sigma * std::int64_t(g) + shift) % m)}}, b);
    }
  }
  for (const PantsLayout& P : layouts) {
    const std::uint32_t band = P.band;
    // Walk each curve with the band on its left from the first junction.
    auto gk = [&](int i, std::uint32_t c, std::int64_t k) {
      const std::int64_t m = fr.count[c];
      return CurveGap{c, std::uint32_t(((std::int64_t(P.j1[i]) + dir(c, band) * k) % m + m) % m)};
    };
    const std::uint32_t nx = fr.count[P.x], ny = fr.count[P.y], nz = fr.count[P.z];
    add_rib(-1, {gk(0, P.x, 0), gk(1, P.y, 0), gk(2, P.z, 0)}, band);
    add_rib(-1, {gk(0, P.x, P.pxy), gk(1, P.y, P.pyz), gk(2, P.z, P.pxz)}, band);
    for (std::uint32_t k = 1; k < P.pxy; ++k) add_rib(-1, {gk(0, P.x, k), gk(1, P.y, ny - k)}, band);
    for (std::uint32_t k = 1; k < P.pyz; ++k) add_rib(-1, {gk(1, P.y, k), gk(2, P.z, nz - k)}, band);
    for (std::uint32_t k = 1; k < P.pxz; ++k) add_rib(-1, {gk(2, P.z, k), gk(0, P.x, nx - k)}, band);
  }
  for (int s = 0; s < 2; ++s)
    for (std::uint32_t v : fr.gap_vertex[s])
      if (v == ~0u) fail("internal: a curve gap has no rib vertex (a band of unexpected topology)");
  return fr;
}

}  // namespace pam
