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
    // Most arguments are already in range, where fmod returns u itself; it
    // was a sixth of the front's time.
    // One length out, fmod(u, L) is u - L exactly (Sterbenz), or u itself
    // below 0: the same values without the call.
    if (u >= 0 && u < L) return u;
    if (u >= L && u < 2 * L) return u - L;
    if (u < 0 && u >= -L) return u + L;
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
  // Arc length of the point closest to q among the segments that meet the
  // arc [from, from + span] (span <= length). O(segments in the arc + log size).
  double closest_within(const Eigen::Vector3d& q, double from, double span) const {
    const std::size_t n = p.size();
    from = wrap(from);
    std::size_t k = std::size_t(std::upper_bound(s.begin(), s.end(), from) - s.begin());
    k = std::min(std::max<std::size_t>(k, 1), n) - 1;
    double best = std::numeric_limits<double>::infinity(), u = from, walked = 0;
    for (std::size_t i = 0; i < n && walked <= span + (s[k + 1] - s[k]); ++i, k = (k + 1) % n) {
      const Eigen::Vector3d a = p[k], d = p[(k + 1) % n] - a;
      const double dd = d.squaredNorm();
      const double t = dd > 0 ? std::clamp((q - a).dot(d) / dd, 0.0, 1.0) : 0.0;
      const double dist = (a + t * d - q).squaredNorm();
      if (dist < best) best = dist, u = s[k] + t * (s[k + 1] - s[k]);
      walked += s[k + 1] - s[k];
    }
    return u;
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

// Squared distance from q to the nearest of every `stride`-th point of c.
double nearest_squared(const Polyline& c, std::size_t stride, const Eigen::Vector3d& q) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < c.size(); i += stride) best = std::min(best, (c.p[i] - q).squaredNorm());
  return best;
}

// At a saddle, the arc of the lone curve x that faces y (its longest cyclic
// run of points nearer y than z), as arc lengths from its start j1 to its
// end j2 walking in direction d (+1: x's own order). False when x does not
// face both (then the caller falls back). O(|x| (|y| + |z|) / stride).
bool facing_split(const Polyline& x, const Polyline& y, const Polyline& z, int d, double& j1, double& j2) {
  const std::size_t n = x.size();
  const std::size_t sx = std::max<std::size_t>(1, n / 400), sy = std::max<std::size_t>(1, y.size() / 400),
                    sz = std::max<std::size_t>(1, z.size() / 400);
  std::vector<std::size_t> at;  // the points of x looked at
  std::vector<char> near_y;
  for (std::size_t i = 0; i < n; i += sx) {
    at.push_back(i);
    near_y.push_back(nearest_squared(y, sy, x.p[i]) < nearest_squared(z, sz, x.p[i]));
  }
  const std::size_t m = at.size();
  std::size_t first = m;  // a point facing z, where runs of y start after
  for (std::size_t i = 0; i < m; ++i)
    if (!near_y[i]) {
      first = i;
      break;
    }
  if (first == m) return false;
  std::size_t best_len = 0, best_start = 0, run = 0, start = 0;
  for (std::size_t k = 1; k <= m; ++k) {
    const std::size_t i = (first + k) % m;
    if (near_y[i]) {
      if (run++ == 0) start = i;
      if (run > best_len) best_len = run, best_start = start;
    } else {
      run = 0;
    }
  }
  if (best_len == 0) return false;
  // The run's ends halfway to the neighbouring points that face z.
  const double step = x.length() * double(sx) / double(n);
  const double lo = x.s[at[best_start]] - 0.5 * step, hi = x.s[at[(best_start + best_len - 1) % m]] + 0.5 * step;
  j1 = x.wrap(d > 0 ? lo : hi);
  j2 = x.wrap(d > 0 ? hi : lo);
  return true;
}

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
    // Saddle geometry: the two curves the saddle joins touch only near it,
    // so the path they share should be short: p_YZ <= max(1, min(n_Y, n_Z)/8),
    // i.e. the lone curve X carries nearly all of Y's and Z's samples.
    for (std::uint32_t b : pants) {
      const auto& cv = ls.bands[b].curves;
      std::uint32_t x = cv[0], y = cv[1], z = cv[2];
      if (ls.curve_level[cv[0]] == ls.curve_level[cv[1]]) x = cv[2], y = cv[0], z = cv[1];
      else if (ls.curve_level[cv[0]] == ls.curve_level[cv[2]]) x = cv[1], y = cv[0], z = cv[2];
      const std::uint32_t ax = arc[x], ay = arc[y], az = arc[z];
      if (ax == ay || ax == az) continue;
      const std::uint32_t cap = std::max<std::uint32_t>(1, std::min(n[ay], n[az]) / 8);
      if (n[ay] + n[az] > n[ax] + 2 * cap) {
        const std::uint32_t want = n[ay] + n[az] - 2 * cap;
        n[ax] = want + (want & 1u);
        changed = true;
      }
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

  // --- Placement: the arc length of every gap of every curve. ---
  // Gap g of a curve (between samples g-1 and g) sits at gap_u[c][g];
  // samples sit halfway between their gaps.
  std::vector<std::vector<double>> gap_u(ncurves);
  auto place_uniform = [&](std::uint32_t c, double gap0) {
    gap_u[c].resize(fr.count[c]);
    for (std::uint32_t g = 0; g < fr.count[c]; ++g) gap_u[c][g] = curve[c].wrap(gap0 + g * spacing(c));
  };
  auto gap_near = [&](std::uint32_t c, double u) {
    std::uint32_t best = 0;
    double bd = std::numeric_limits<double>::infinity();
    const double L = curve[c].length();
    for (std::uint32_t g = 0; g < fr.count[c]; ++g) {
      const double d = std::abs(curve[c].wrap(gap_u[c][g] - u + 0.5 * L) - 0.5 * L);
      if (d < bd) bd = d, best = g;
    }
    return best;
  };
  struct PantsLayout {
    std::uint32_t band;
    std::uint32_t c[3];   // x, y, z
    std::uint32_t p[3];   // p[k]: edges shared by curve k and curve k+1 (mod 3): pxy, pyz, pzx
    std::uint32_t j1[3];  // gap at the first junction on each curve
  };
  std::vector<PantsLayout> layouts;
  // The gaps a junction layout fixed (its two junctions) on the curves it placed.
  std::vector<std::vector<std::uint32_t>> pinned(ncurves);
  for (std::uint32_t b : pants) {
    const LevelBand& B = ls.bands[b];
    PantsLayout P{};
    P.band = b;
    // X: the curve alone on its side (its level differs); Y, Z: the two the
    // saddle joins.
    const auto& cv = B.curves;
    if (ls.curve_level[cv[0]] == ls.curve_level[cv[1]]) P.c[0] = cv[2], P.c[1] = cv[0], P.c[2] = cv[1];
    else if (ls.curve_level[cv[0]] == ls.curve_level[cv[2]]) P.c[0] = cv[1], P.c[1] = cv[0], P.c[2] = cv[2];
    else P.c[0] = cv[0], P.c[1] = cv[1], P.c[2] = cv[2];
    const std::uint32_t n0 = fr.count[P.c[0]], n1 = fr.count[P.c[1]], n2 = fr.count[P.c[2]];
    P.p[0] = (n0 + n1 - n2) / 2;
    P.p[1] = (n1 + n2 - n0) / 2;
    P.p[2] = (n2 + n0 - n1) / 2;
    if (P.p[0] < 1 || P.p[1] < 1 || P.p[2] < 1) fail("inconsistent counts at a saddle");
    // Geometry of a saddle (gradient flow): every point of X flows up to Y
    // or Z, so X's arc facing Y carries nearly all of Y and its other arc
    // nearly all of Z; Y and Z touch only near the saddle, where they come
    // closest. So path Y-Z (p[1] edges) goes on short arcs of Y and Z
    // centred at their closest points, and X splits at the points nearest
    // the two ends of that path.
    const std::uint32_t X = P.c[0], Yc = P.c[1], Zc = P.c[2];
    const Polyline &Y = curve[Yc], &Z = curve[Zc], &Xp = curve[X];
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
    const int dy = dir(Yc, b), dz = dir(Zc, b);
    const double ly = std::min(double(P.p[1]) * spacing(Yc), 0.3 * Y.length());
    const double lz = std::min(double(P.p[1]) * spacing(Zc), 0.3 * Z.length());
    double J1[3], J2[3];
    J1[1] = Y.s[by] - dy * 0.5 * ly, J2[1] = Y.s[by] + dy * 0.5 * ly;  // Y: arc 1 (J1 -> J2) faces Z
    J2[2] = Z.s[bz] - dz * 0.5 * lz, J1[2] = Z.s[bz] + dz * 0.5 * lz;  // Z: arc 2 (J2 -> J1) faces Y
    // X splits where it stops facing Y and starts facing Z: its longest
    // run of points nearer Y than Z is the arc that shares path X-Y, walked
    // J1 -> J2 with the band on the left. The points of X closest to the
    // junctions' midpoints (the saddle) can instead lie anywhere on X (a
    // notch of X near the saddle takes both), and the path then pairs
    // X's samples with Y's across the loop: the rib vertices fall inside
    // Y and the theta loop folds.
    if (!facing_split(Xp, Y, Z, dir(X, b), J1[0], J2[0])) {
      J1[0] = Xp.closest(0.5 * (Y.at(J1[1]) + Z.at(J1[2])));
      J2[0] = Xp.closest(0.5 * (Y.at(J2[1]) + Z.at(J2[2])));
    }
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t c = P.c[k];
      const Polyline& C = curve[c];
      const int d = dir(c, b);
      const std::uint32_t p1 = P.p[k], p2 = fr.count[c] - p1;
      if (gap_u[c].empty()) {
        // Walking with the band on the left (native direction times d): p1
        // gaps from J1 to J2, then p2 back to J1; gap q of the walk is native
        // gap (d q) mod n, so gap 0 is J1.
        const double L = C.length();
        double len1 = C.wrap(d * (J2[k] - J1[k]));
        if (len1 <= 0 || len1 >= L) len1 = L * p1 / fr.count[c];
        const double len2 = L - len1;
        const std::uint32_t n = fr.count[c];
        gap_u[c].resize(n);
        for (std::uint32_t q = 0; q < n; ++q) {
          const double u = q <= p1 ? J1[k] + d * (len1 * q / p1) : J1[k] + d * (len1 + len2 * (q - p1) / p2);
          gap_u[c][std::size_t((std::int64_t(n) + d * std::int64_t(q)) % std::int64_t(n))] = C.wrap(u);
        }
        P.j1[k] = 0;
        pinned[c] = {0, std::uint32_t((std::int64_t(n) + d * std::int64_t(p1)) % std::int64_t(n))};
      } else {
        P.j1[k] = gap_near(c, J1[k]);
      }
    }
    layouts.push_back(P);
  }
  // Cylinders carry the placement outward from placed curves (the front),
  // so consecutive rib loops line up without twist; chains with no saddle
  // start anywhere.
  std::vector<std::vector<std::uint32_t>> curve_bands(ncurves);
  for (std::uint32_t b = 0; b < nbands; ++b)
    if (ls.bands[b].is_cylinder())
      for (std::uint32_t c : ls.bands[b].curves) curve_bands[c].push_back(b);
  std::vector<std::int8_t> aligned(nbands, 0);  // the second curve was placed from the first
  std::deque<std::uint32_t> queue;
  for (std::uint32_t c = 0; c < ncurves; ++c)
    if (!gap_u[c].empty()) queue.push_back(c);
  for (std::uint32_t start = 0;; ++start) {
    while (!queue.empty()) {
      const std::uint32_t x = queue.front();
      queue.pop_front();
      for (std::uint32_t b : curve_bands[x]) {
        const auto& cs = ls.bands[b].curves;
        const std::uint32_t y = cs[0] == x ? cs[1] : cs[0];
        if (!gap_u[y].empty()) continue;
        // Gap 0 of y opposite gap 0 of x; the others at x's arc-length
        // fractions relaxed part of the way to even spacing, so uneven
        // spacing forced at a saddle fades out along the branch (the
        // paper's smoothing of each new curve in the parameter domain).
        // The step is a sixteenth of the way across a band as wide as the
        // samples' spacing, proportionally less across a thinner one and at
        // most a quarter: each step moves the samples along the curve, and
        // once that moves a quad's upper rib vertices further from its lower
        // ones than the band is wide, the two rows sit on parts of the
        // surface that curve away from each other and the quad folds. Thin
        // bands stack where the error-driven levels go (below the saddles of
        // hands and feet), and smaller steps fold fewer quads on every kind
        // of band (quarter steps everywhere before: most of the folds on
        // the Max Planck head, the armadillo's feet and the arm's fingers).
        const std::uint32_t m = fr.count[x];
        const int sigma = -dir(x, b) * dir(y, b);
        const double u0 = curve[y].closest(curve[x].at(gap_u[x][0])), Lx = curve[x].length(), Ly = curve[y].length();
        std::vector<double> t(m, 0.0);
        for (std::uint32_t g = 1; g < m; ++g) t[g] = curve[x].wrap(gap_u[x][g] - gap_u[x][0]) / Lx;
        // The band's mean width, from x's gaps (about 8 of them) to y
        // near where they land, over y's spacing Ly / m.
        double apart = 0;
        std::uint32_t looked = 0;
        const double window = std::min(0.25 * Ly, 1.5 * Ly / m);
        for (std::uint32_t g = 0; g < m; g += std::max<std::uint32_t>(1, m / 8), ++looked) {
          const Eigen::Vector3d q = curve[x].at(gap_u[x][g]);
          apart += (curve[y].at(curve[y].closest_within(q, u0 + sigma * t[g] * Ly - window, 2 * window)) - q).norm();
        }
        const double rate = std::min(0.25, apart / looked / (Ly / m) / 16);
        gap_u[y].resize(m);
        for (std::uint32_t g = 0; g < m; ++g)
          gap_u[y][std::size_t((std::int64_t(m) + sigma * std::int64_t(g)) % std::int64_t(m))] =
              curve[y].wrap(u0 + sigma * ((1 - rate) * t[g] + rate * double(g) / m) * Ly);
        aligned[b] = 1;
        queue.push_back(y);
      }
    }
    while (start < ncurves && !gap_u[start].empty()) ++start;
    if (start >= ncurves) break;
    place_uniform(start, 0);
    queue.push_back(start);
  }

  // --- Cylinders between curves placed apart (by two junctions, or two
  // chains' starts): gap g of x faces gap sigma*g + shift of y, the cyclic
  // shift that brings them closest. ---
  std::vector<std::uint32_t> band_shift(nbands, 0);
  for (std::uint32_t b = 0; b < nbands; ++b) {
    if (!ls.bands[b].is_cylinder() || aligned[b]) continue;
    std::uint32_t x = ls.bands[b].curves[0], y = ls.bands[b].curves[1];
    const std::uint32_t m = fr.count[x];
    const int sigma = -dir(x, b) * dir(y, b);
    std::vector<Eigen::Vector3d> gx(m), gy(m);
    for (std::uint32_t g = 0; g < m; ++g) gx[g] = curve[x].at(gap_u[x][g]), gy[g] = curve[y].at(gap_u[y][g]);
    const std::uint32_t stride = std::max<std::uint32_t>(1, m / 32);
    double best = std::numeric_limits<double>::infinity();
    std::uint32_t shift = 0;
    for (std::uint32_t sh = 0; sh < m; ++sh) {
      double cost = 0;
      for (std::uint32_t g = 0; g < m; g += stride)
        cost += (gx[g] - gy[(std::int64_t(m) * 2 + sigma * std::int64_t(g) + sh) % m]).squaredNorm();
      if (cost < best) best = cost, shift = sh;
    }
    band_shift[b] = shift;
    // Across a band thinner than the spacing, the two curves nearly
    // coincide, and each junction spaced its own samples evenly between its
    // two junction gaps: the quads of the band then join samples that lie
    // apart along the curves and fold. Move the free gaps of one curve (one
    // a junction placed, whose only fixed gaps are its two junctions) to the
    // points closest to the other's, in order.
    auto partner = [&](std::uint32_t g) {  // gap of y facing gap g of x
      return std::uint32_t((std::int64_t(m) * 2 + sigma * std::int64_t(g) + shift) % m);
    };
    std::vector<std::uint32_t> facing(m);  // gap of x facing gap h of y
    for (std::uint32_t g = 0; g < m; ++g) facing[partner(g)] = g;
    if (pinned[y].empty()) {
      if (pinned[x].empty()) continue;
      std::swap(x, y);
      std::vector<std::uint32_t> inverse(m);
      for (std::uint32_t h = 0; h < m; ++h) inverse[facing[h]] = h;
      facing.swap(inverse);
    }
    const double Ly = curve[y].length(), window = std::min(0.5 * Ly, 4 * Ly / m);
    auto closest_on_y = [&](std::uint32_t h) {
      return curve[y].closest_within(curve[x].at(gap_u[x][facing[h]]), gap_u[y][h] - window, 2 * window);
    };
    std::vector<double> want(m);
    double apart = 0;  // summed distance from x's gaps to y
    for (std::uint32_t h = 0; h < m; ++h) {
      want[h] = closest_on_y(h);
      apart += (curve[y].at(want[h]) - curve[x].at(gap_u[x][facing[h]])).norm();
    }
    if (apart / Ly >= 1) continue;  // the mean width over the spacing Ly / m
    // Offsets along y's own direction from its first junction gap, kept
    // increasing by at least a tenth of the spacing; the junction gaps stay
    // (moving them too, to x's nearest gaps, bent the theta loops: more
    // folds on the bunny and fertility, a worse worst quad on the hand).
    const std::uint32_t p0 = pinned[y][0];
    std::vector<char> fixed(m, 0);
    for (std::uint32_t h : pinned[y]) fixed[h] = 1;
    const double base = gap_u[y][p0];
    std::vector<double> o(m + 1);
    const double gapmin = 0.1 * Ly / m;
    bool ok = true;
    for (std::uint32_t i = 1; i < m && ok; ++i) {
      const std::uint32_t h = (p0 + i) % m;
      const double cur = curve[y].wrap(gap_u[y][h] - base);
      double w = curve[y].wrap(want[h] - base);
      if (w - cur > 0.5 * Ly) w -= Ly;
      if (cur - w > 0.5 * Ly) w += Ly;
      o[i] = fixed[h] ? cur : std::max(w, o[i - 1] + gapmin);
      ok = o[i] > o[i - 1];
    }
    o[m] = Ly;
    for (std::uint32_t i = m - 1; i >= 1 && ok; --i) {
      if (!fixed[(p0 + i) % m]) o[i] = std::min(o[i], o[i + 1] - gapmin);
      ok = o[i] > o[i - 1] && o[i + 1] > o[i];
    }
    if (!ok) continue;
    for (std::uint32_t i = 1; i < m; ++i) gap_u[y][(p0 + i) % m] = curve[y].wrap(base + o[i]);
  }

  // --- Samples, halfway between their gaps. ---
  fr.sample_point.resize(fr.sample_base[ncurves]);
  fr.sample_triangle.resize(fr.sample_base[ncurves]);
  for (std::uint32_t c = 0; c < ncurves; ++c)
    for (std::uint32_t k = 0; k < fr.count[c]; ++k) {
      const double a = gap_u[c][k], b = gap_u[c][(k + 1) % fr.count[c]];
      fr.sample_point[fr.sample_base[c] + k] = curve[c].at(a + 0.5 * curve[c].wrap(b - a), &fr.sample_triangle[fr.sample_base[c] + k]);
    }

  // --- Rib vertices (faces of the pre-dual mesh). ---
  for (int s = 0; s < 2; ++s) fr.gap_vertex[s].assign(fr.sample_base[ncurves], ~0u);
  fr.rib_begin.push_back(0);
  auto add_rib = [&](std::int64_t pole, std::initializer_list<CurveGap> gaps, std::uint32_t band) {
    const std::uint32_t r = std::uint32_t(fr.rib_pole.size());
    fr.rib_pole.push_back(pole);
    double low = std::numeric_limits<double>::infinity(), high = -low;
    for (const std::uint32_t c : ls.bands[band].curves) {
      low = std::min(low, ls.levels[ls.curve_level[c]]);
      high = std::max(high, ls.levels[ls.curve_level[c]]);
    }
    fr.rib_low.push_back(low);
    fr.rib_high.push_back(high);
    for (const CurveGap& g : gaps) {
      fr.rib_gaps.push_back(g);
      fr.gap_vertex[side(g.curve, band)][fr.sample_base[g.curve] + g.gap] = r;
    }
    fr.rib_begin.push_back(std::uint32_t(fr.rib_gaps.size()));
    return r;
  };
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
      const std::uint32_t shift = band_shift[b];
      for (std::uint32_t g = 0; g < m; ++g)
        add_rib(-1, {{x, g}, {y, std::uint32_t((std::int64_t(m) * 2 + sigma * std::int64_t(g) + shift) % m)}}, b);
    }
  }
  for (const PantsLayout& P : layouts) {
    // Theta loop (Figure 4d): junctions J1, J2 and three paths; path k is
    // shared by curve k (walked J1 -> J2) and curve k+1 (walked J2 -> J1 on
    // its second arc).
    auto gk = [&](int k, std::int64_t q) {
      const std::uint32_t c = P.c[k];
      const std::int64_t m = fr.count[c];
      return CurveGap{c, std::uint32_t(((std::int64_t(P.j1[k]) + dir(c, P.band) * q) % m + m) % m)};
    };
    add_rib(-1, {gk(0, 0), gk(1, 0), gk(2, 0)}, P.band);
    add_rib(-1, {gk(0, P.p[0]), gk(1, P.p[1]), gk(2, P.p[2])}, P.band);
    for (int k = 0; k < 3; ++k) {
      const int next = (k + 1) % 3;
      const std::int64_t n_next = fr.count[P.c[next]];
      for (std::uint32_t q = 1; q < P.p[k]; ++q) add_rib(-1, {gk(k, q), gk(next, n_next - q)}, P.band);
    }
  }
  for (int s = 0; s < 2; ++s)
    for (std::uint32_t v : fr.gap_vertex[s])
      if (v == ~0u) fail("internal: a curve gap has no rib vertex (a band of unexpected topology)");
  return fr;
}

}  // namespace pam
