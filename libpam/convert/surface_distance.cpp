// libpam/convert — closest points and two-sided distance.
#include "convert/surface_distance.h"

#include <Eigen/Geometry>
#include <unsupported/Eigen/BVH>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cmath>
#include <limits>

namespace pam {

Eigen::Vector3d closest_point_on_triangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                          const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  if (!(ab.cross(ac).squaredNorm() > 1e-30 * ab.squaredNorm() * ac.squaredNorm())) {
    // Degenerate (collinear or point) triangle: the closest of its edges.
    auto on_segment = [&](const Eigen::Vector3d& x, const Eigen::Vector3d& y) {
      const Eigen::Vector3d d = y - x;
      const double dd = d.squaredNorm();
      return Eigen::Vector3d(dd > 0 ? x + std::clamp((p - x).dot(d) / dd, 0.0, 1.0) * d : x);
    };
    Eigen::Vector3d best = on_segment(a, b);
    for (const Eigen::Vector3d& q : {on_segment(b, c), on_segment(c, a)})
      if ((q - p).squaredNorm() < (best - p).squaredNorm()) best = q;
    return best;
  }
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + (d1 / (d1 - d3)) * ab;
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + (d2 / (d2 - d6)) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
  const double sum = va + vb + vc;
  const double denom = 1 / sum;
  return a + ab * (vb * denom) + ac * (vc * denom);
}

namespace {
using Box = Eigen::AlignedBox3d;
}  // namespace

}  // namespace pam

namespace Eigen {
// KdBVH needs the bounding box of an object (here a triangle id).
inline pam::Box bounding_box(const std::pair<int, pam::Box>& t) { return t.second; }
}  // namespace Eigen

namespace pam {

struct TriangleIndex::Impl {
  using Object = std::pair<int, Box>;
  const TriangleMesh* mesh;
  std::vector<Object> objects;
  Eigen::KdBVH<double, 3, Object> tree;
};

TriangleIndex::TriangleIndex(const TriangleMesh& mesh) : impl_(std::make_unique<Impl>()) {
  impl_->mesh = &mesh;
  impl_->objects.reserve(std::size_t(mesh.triangles.rows()));
  for (Eigen::Index t = 0; t < mesh.triangles.rows(); ++t) {
    Box box;
    for (int c = 0; c < 3; ++c) box.extend(mesh.positions.row(mesh.triangles(t, c)).transpose());
    impl_->objects.emplace_back(int(t), box);
  }
  impl_->tree.init(impl_->objects.begin(), impl_->objects.end());
}
TriangleIndex::~TriangleIndex() = default;
TriangleIndex::TriangleIndex(TriangleIndex&&) noexcept = default;

namespace {
struct ClosestMinimizer {
  using Scalar = double;
  const TriangleMesh& mesh;
  Eigen::Vector3d p;
  Eigen::Vector3d best_point = Eigen::Vector3d::Zero();
  int best_triangle = -1;
  double minimumOnVolume(const Box& box) const { return box.squaredExteriorDistance(p); }
  double minimumOnObject(const std::pair<int, Box>& o) {
    const Eigen::Vector3d q = closest_point_on_triangle(p, mesh.positions.row(mesh.triangles(o.first, 0)).transpose(),
                                                        mesh.positions.row(mesh.triangles(o.first, 1)).transpose(),
                                                        mesh.positions.row(mesh.triangles(o.first, 2)).transpose());
    const double d = (q - p).squaredNorm();
    if (best_triangle < 0 || d < (best_point - p).squaredNorm()) {
      best_point = q;
      best_triangle = o.first;
    }
    return d;
  }
};
}  // namespace

Eigen::Vector3d TriangleIndex::closest(const Eigen::Vector3d& p, int* triangle) const {
  ClosestMinimizer m{*impl_->mesh, p};
  Eigen::BVMinimize(impl_->tree, m);
  if (triangle) *triangle = m.best_triangle;
  return m.best_point;
}

SurfaceDistance two_sided_distance(const TriangleMesh& a, const TriangleMesh& b) {
  double max = 0, sum = 0;
  std::size_t count = 0;
  auto one_side = [&](const TriangleMesh& from, const TriangleMesh& to) {
    const TriangleIndex index(to);
    auto measure = [&](const Eigen::Vector3d& p) {
      const double d = (index.closest(p) - p).norm();
      if (d > max && std::getenv("PAMESH_DEBUG_DIST")) std::fprintf(stderr, "max %g at %g %g %g (%s)\n", d, p[0], p[1], p[2], &from == &a ? "input" : "pam");
      max = std::max(max, d);
      sum += d * d;
      ++count;
    };
    for (Eigen::Index v = 0; v < from.positions.rows(); ++v) measure(from.positions.row(v).transpose());
    for (Eigen::Index t = 0; t < from.triangles.rows(); ++t) {
      Eigen::Vector3d c = Eigen::Vector3d::Zero();
      for (int k = 0; k < 3; ++k) c += from.positions.row(from.triangles(t, k)).transpose();
      measure(c / 3);
    }
  };
  one_side(a, b);
  one_side(b, a);
  return {max, count ? std::sqrt(sum / double(count)) : 0.0};
}

}  // namespace pam
