// Tests of the closest-point index (convert/surface_distance): exact against
// a linear scan for points near and far from the surface, with and without
// a hint, the ball test `within` against the same scan, and the two-sided distance of a mesh to itself and to a shifted
// copy.
#include "convert/surface_distance.h"
#include "examples/implicit_creature.h"

#include <gtest/gtest.h>

#include <random>

namespace pam {
namespace {

TEST(TriangleIndex, ClosestPointsMatchALinearScan) {
  const TriangleMesh t = make_creature({3, 24});
  const TriangleIndex index(t);
  const Eigen::Vector3d lo = t.positions.colwise().minCoeff(), hi = t.positions.colwise().maxCoeff();
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-0.2, 1.2);
  std::uniform_int_distribution<int> any_triangle(0, int(t.triangles.rows()) - 1);
  for (int q = 0; q < 400; ++q) {
    // Half the points in and around the bounding box, half just off the surface.
    Eigen::Vector3d p;
    if (q % 2 == 0) {
      for (int c = 0; c < 3; ++c) p[c] = lo[c] + u(rng) * (hi[c] - lo[c]);
    } else {
      p = t.positions.row(any_triangle(rng) % t.positions.rows()).transpose() + 0.01 * Eigen::Vector3d(u(rng), u(rng), u(rng));
    }
    double scan = INFINITY;
    for (Eigen::Index i = 0; i < t.triangles.rows(); ++i) {
      const Eigen::Vector3d c = closest_point_on_triangle(p, t.positions.row(t.triangles(i, 0)).transpose(),
                                                          t.positions.row(t.triangles(i, 1)).transpose(),
                                                          t.positions.row(t.triangles(i, 2)).transpose());
      scan = std::min(scan, (c - p).norm());
    }
    int tri = -1;
    const Eigen::Vector3d c = index.closest(p, &tri);
    EXPECT_NEAR((c - p).norm(), scan, 1e-12) << "query " << q;
    ASSERT_GE(tri, 0);
    // The hint (right, random or out of range) never changes the distance.
    for (int hint : {tri, any_triangle(rng), -5, int(t.triangles.rows()) + 3}) {
      int h = -1;
      EXPECT_NEAR((index.closest(p, &h, hint) - p).norm(), scan, 1e-12) << "query " << q << " hint " << hint;
    }
    // within(p, r) answers |closest - p| <= r on either side of the distance.
    EXPECT_TRUE(index.within(p, scan * (1 + 1e-9) + 1e-15)) << "query " << q;
    if (scan > 1e-9) {
      EXPECT_FALSE(index.within(p, scan * (1 - 1e-9))) << "query " << q;
    }
    EXPECT_FALSE(index.within(p, -1.0));
  }
}

// points_within answers TriangleIndex::within for every point, for points
// on, near and far from the surface and radii below and above the spacing
// of its vertices (so both its vertex test and its triangle test decide).
TEST(TriangleIndex, PointsWithinMatchesTheIndexForEveryPoint) {
  const TriangleMesh t = make_creature({3, 24});
  const TriangleIndex index(t);
  const Eigen::Vector3d lo = t.positions.colwise().minCoeff(), hi = t.positions.colwise().maxCoeff();
  const double diagonal = (hi - lo).norm();
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-0.2, 1.2), w(-1, 1);
  std::vector<Eigen::Vector3d> points;
  for (int q = 0; q < 3000; ++q) {
    Eigen::Vector3d p;
    if (q % 3 == 0) {
      for (int c = 0; c < 3; ++c) p[c] = lo[c] + u(rng) * (hi[c] - lo[c]);
    } else {
      p = t.positions.row(q % t.positions.rows()).transpose() + 0.02 * diagonal * Eigen::Vector3d(w(rng), w(rng), w(rng));
    }
    points.push_back(p);
  }
  for (const double radius : {0.001, 0.005, 0.02, 0.1}) {
    const std::vector<bool> near = points_within(t, points, radius * diagonal);
    ASSERT_EQ(near.size(), points.size());
    std::size_t in = 0;
    for (std::size_t i = 0; i < points.size(); ++i) {
      EXPECT_EQ(near[i], index.within(points[i], radius * diagonal)) << "point " << i << " radius " << radius;
      in += near[i];
    }
    EXPECT_GT(in, 0u);
    EXPECT_LT(in, points.size());
  }
  EXPECT_EQ(points_within(t, points, 0), std::vector<bool>(points.size(), false));
  EXPECT_EQ(points_within(t, points, NAN), std::vector<bool>(points.size(), false));
}

TEST(TriangleIndex, EmptyMeshHasNoPointWithinAnyRadius) {
  const TriangleMesh empty;
  const TriangleIndex index(empty);
  EXPECT_FALSE(index.within(Eigen::Vector3d::Zero(), 1e9));
}

TEST(TwoSidedDistance, ZeroToItselfAndTheShiftToACopy) {
  const TriangleMesh t = make_creature({2, 24});
  EXPECT_NEAR(two_sided_distance(t, t).max, 0, 1e-12);
  TriangleMesh moved = t;
  moved.positions.col(2).array() += 1e-3;
  const SurfaceDistance d = two_sided_distance(t, moved);
  EXPECT_LE(d.max, 1e-3 + 1e-12);
  EXPECT_GT(d.max, 0.5e-3);
  EXPECT_LE(d.rms, d.max);
}

}  // namespace
}  // namespace pam
