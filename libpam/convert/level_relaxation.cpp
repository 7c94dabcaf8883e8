// libpam/convert — levels evened out between critical values (level_relaxation.h).
#include "convert/level_relaxation.h"

#include <algorithm>
#include <cmath>

namespace pam {

std::vector<double> critical_values(const TriangleMesh& mesh, const Eigen::VectorXd& f) {
  // Around a vertex, each triangle corner is one edge of its link; the link
  // changes between above and below at the corners whose other two
  // vertices lie on different sides (Banchoff 1970): twice at a regular
  // vertex.
  std::vector<int> changes(std::size_t(mesh.positions.rows()), 0);
  for (Eigen::Index t = 0; t < mesh.triangles.rows(); ++t)
    for (int c = 0; c < 3; ++c) {
      const int v = mesh.triangles(t, c), a = mesh.triangles(t, (c + 1) % 3),
                b = mesh.triangles(t, (c + 2) % 3);
      if ((f[a] > f[v]) != (f[b] > f[v])) ++changes[std::size_t(v)];
    }
  std::vector<double> out;
  for (std::size_t v = 0; v < changes.size(); ++v)
    if (changes[v] != 2) out.push_back(f[Eigen::Index(v)]);
  std::sort(out.begin(), out.end());
  return out;
}

namespace {

// Piecewise-linear map through knots x (ascending) to y, linear beyond the ends.
double through(const std::vector<double>& x, const std::vector<double>& y, double at) {
  std::size_t k = std::size_t(std::upper_bound(x.begin(), x.end(), at) - x.begin());
  k = std::clamp<std::size_t>(k, 1, x.size() - 1) - 1;
  const double d = x[k + 1] - x[k];
  return d > 0 ? y[k] + (at - x[k]) / d * (y[k + 1] - y[k]) : y[k];
}

}  // namespace

std::vector<std::pair<double, double>> relax_levels(std::vector<double>& levels,
                                                    const std::vector<double>& reference, double lo,
                                                    double hi, const std::vector<double>& critical,
                                                    int iterations) {
  std::vector<std::pair<double, double>> changed;
  const std::size_t n = levels.size(), r = reference.size();
  if (n < 3 || r == 0 || iterations <= 0 || !(lo < hi)) return changed;
  // The reference levels sit at equal steps of surface distance, the first
  // and last half a step from the extremes (place_levels): in their index
  // u, surface spacing is even.
  std::vector<double> fx{lo}, ux{-0.5};
  for (std::size_t i = 0; i < r; ++i)
    if (reference[i] > fx.back() && reference[i] < hi)
      fx.push_back(reference[i]), ux.push_back(double(i));
  fx.push_back(hi), ux.push_back(double(r) - 0.5);
  std::vector<double> u(n), low(n), high(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double x = levels[i];
    const auto above = std::upper_bound(critical.begin(), critical.end(), x);
    const double c0 = above == critical.begin() ? lo : std::max(lo, *(above - 1));
    const double c1 = above == critical.end() ? hi : std::min(hi, *above);
    const double w = c1 - c0;
    // The middle half of the critical interval, widened to hold x: the
    // level stays clear of both critical values, so the curves keep away
    // from the critical vertices as much as before.
    low[i] = through(fx, ux, std::min(x, c0 + 0.25 * w));
    high[i] = through(fx, ux, std::max(x, c1 - 0.25 * w));
    u[i] = through(fx, ux, x);
  }
  std::vector<double> next = u;
  for (int it = 0; it < iterations; ++it) {
    for (std::size_t i = 1; i + 1 < n; ++i)
      next[i] = std::clamp(0.5 * u[i] + 0.25 * (u[i - 1] + u[i + 1]), low[i], high[i]);
    u.swap(next);
  }
  std::vector<double> moved = levels;
  for (std::size_t i = 1; i + 1 < n; ++i)
    if (std::abs(u[i] - through(fx, ux, levels[i])) >= 0.01) moved[i] = through(ux, fx, u[i]);
  // Averaging keeps the order and the clamps keep each level inside its own
  // interval; should two levels of one interval meet at a bound, or a level
  // leave (lo, hi) by rounding, nothing is moved.
  for (std::size_t i = 0; i < n; ++i)
    if (!(moved[i] > lo && moved[i] < hi) || (i > 0 && !(moved[i] > moved[i - 1]))) return changed;
  for (std::size_t i = 1; i + 1 < n; ++i) {
    if (moved[i] == levels[i]) continue;
    const double a = i >= 2 ? std::min(moved[i - 2], levels[i - 2]) : lo;
    const double b = i + 2 < n ? std::max(moved[i + 2], levels[i + 2]) : hi;
    changed.emplace_back(a, b);
  }
  levels.swap(moved);
  return changed;
}

}  // namespace pam
