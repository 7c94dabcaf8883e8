// libpam/convert — tie-breaking perturbation of a field.
#include "convert/field_perturbation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <vector>

namespace pam {

Eigen::VectorXd distinct_values(const TriangleMesh& mesh, const Eigen::VectorXd& f) {
  const Eigen::Index n = f.size();
  if (n < 2) return f;
  std::vector<Eigen::Index> order(static_cast<std::size_t>(n));
  std::iota(order.begin(), order.end(), Eigen::Index(0));
  std::sort(order.begin(), order.end(), [&](Eigen::Index a, Eigen::Index b) { return f[a] < f[b] || (f[a] == f[b] && a < b); });
  double gap = std::numeric_limits<double>::infinity();
  bool tied = false;
  for (std::size_t i = 1; i < order.size(); ++i) {
    const double d = f[order[i]] - f[order[i - 1]];
    if (d > 0) gap = std::min(gap, d);
    else tied = true;
  }
  if (!tied || !std::isfinite(gap)) return f;
  // A generic direction (no axis, no simple diagonal) for the linear part.
  const Eigen::Vector3d dir = Eigen::Vector3d(1, 1.6180339887498949, 2.6180339887498949).normalized();
  Eigen::VectorXd g = mesh.positions * dir;
  const double span = std::max(g.maxCoeff() - g.minCoeff(), std::numeric_limits<double>::min());
  g = (g.array() - g.minCoeff()) / span;  // in [0, 1]
  Eigen::VectorXd out = f + (0.25 * gap) * g;
  // What is still tied (equal values and equal g, or a gap below rounding)
  // is spread by id, one representable step at a time, never past the
  // next distinct value.
  std::sort(order.begin(), order.end(),
            [&](Eigen::Index a, Eigen::Index b) { return out[a] < out[b] || (out[a] == out[b] && a < b); });
  for (std::size_t i = 1; i < order.size(); ++i)
    if (!(out[order[i]] > out[order[i - 1]])) out[order[i]] = std::nextafter(out[order[i - 1]], INFINITY);
  return out;
}

}  // namespace pam
