// libpam/convert — level values at equal surface spacing (§4, §8).
#include "convert/level_placement.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace pam {

std::vector<double> place_levels(const TriangleMesh& mesh, const Eigen::VectorXd& f, std::uint32_t count,
                                 LevelSpacing spacing, double* mean_spacing) {
  const double lo = f.minCoeff(), hi = f.maxCoeff();
  std::vector<double> levels;
  if (!(lo < hi) || count == 0) return levels;
  // Histograms of area and level-set length over f, each triangle spread
  // evenly over its range of f: its area A, and its length measure A |grad f|
  // (∫ length dc over the triangle).
  const std::size_t bins = std::max<std::size_t>(64, 32 * std::size_t(count));
  const double width = (hi - lo) / double(bins);
  std::vector<double> area(bins + 1, 0), length(bins + 1, 0);  // difference arrays
  double total_area = 0, total_length = 0;
  for (Eigen::Index t = 0; t < mesh.triangles.rows(); ++t) {
    const int i = mesh.triangles(t, 0), j = mesh.triangles(t, 1), k = mesh.triangles(t, 2);
    const Eigen::Vector3d a = mesh.positions.row(i), b = mesh.positions.row(j), c = mesh.positions.row(k);
    const Eigen::Vector3d n = (b - a).cross(c - a);
    const double A2 = n.norm();  // twice the area
    if (!(A2 > 0)) continue;
    // Gradient of the linear interpolant: (f_i (c-b) + f_j (a-c) + f_k (b-a)) x n / |n|^2.
    const Eigen::Vector3d g = n.cross(f[i] * (c - b) + f[j] * (a - c) + f[k] * (b - a)) / (A2 * A2);
    const double f0 = std::min({f[i], f[j], f[k]}), f1 = std::max({f[i], f[j], f[k]});
    const double A = 0.5 * A2, len = A * g.norm();
    std::size_t b0 = std::size_t(std::clamp((f0 - lo) / width, 0.0, double(bins - 1)));
    std::size_t b1 = std::size_t(std::clamp((f1 - lo) / width, 0.0, double(bins - 1)));
    const double span = double(b1 - b0 + 1);
    area[b0] += A / span, area[b1 + 1] -= A / span;
    length[b0] += len / span, length[b1 + 1] -= len / span;
    total_area += A;
    total_length += len;
  }
  std::vector<double> D(bins + 1, 0);  // D at bin boundaries
  double a = 0, l = 0;
  for (std::size_t b = 0; b < bins; ++b) {
    a += area[b];
    l += length[b];
    // Mean distance across the bin: its area over the level length Λ = l / width.
    const double step = spacing == LevelSpacing::Surface ? (l > 0 ? a / l * width : 0) : width;
    D[b + 1] = D[b] + std::max(step, 0.0);
  }
  const double total = D[bins];
  for (std::uint32_t i = 0; i < count; ++i) {
    const double target = (i + 0.5) / count * total;
    const std::size_t b = std::size_t(std::upper_bound(D.begin(), D.end(), target) - D.begin());
    const std::size_t k = std::clamp<std::size_t>(b, 1, bins) - 1;
    const double seg = D[k + 1] - D[k];
    const double t = seg > 0 ? (target - D[k]) / seg : 0.5;
    levels.push_back(lo + (double(k) + t) * width);
  }
  // Keep levels off vertex values (the half-open rule would handle them,
  // but a cut on a vertex makes a zero-length segment) and distinct.
  std::vector<double> sorted(f.data(), f.data() + f.size());
  std::sort(sorted.begin(), sorted.end());
  for (double& c : levels) {
    auto it = std::lower_bound(sorted.begin(), sorted.end(), c);
    if (it != sorted.end() && *it == c) {
      auto next = std::upper_bound(sorted.begin(), sorted.end(), c);
      c = next == sorted.end() ? c : 0.5 * (c + *next);
    }
  }
  std::sort(levels.begin(), levels.end());
  levels.erase(std::unique(levels.begin(), levels.end()), levels.end());
  levels.erase(std::remove_if(levels.begin(), levels.end(), [&](double c) { return !(c > lo && c < hi); }), levels.end());
  // Surface spacing: D is already a distance. Field spacing: the mean
  // distance per unit of f (area over the integrated level length) times the step.
  if (mean_spacing)
    *mean_spacing = spacing == LevelSpacing::Surface ? total / count
                    : total_length > 0                ? total_area / total_length * (hi - lo) / double(count)
                                                      : 0;
  return levels;
}

}  // namespace pam
