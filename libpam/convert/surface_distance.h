// libpam/convert — closest points on a triangle mesh and the two-sided
// distance between two surfaces: the projection the dual uses (§4) and the
// quality report of a conversion.
#pragma once

#include "convert/scalar_field.h"
#include "mesh/progress.h"

#include <Eigen/Core>

#include <cstdint>
#include <memory>
#include <vector>

namespace pam {

// Closest point to p on triangle abc (Ericson, Real-Time Collision
// Detection, 5.1.5). O(1).
Eigen::Vector3d closest_point_on_triangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                          const Eigen::Vector3d& b, const Eigen::Vector3d& c);

// A bounding-volume hierarchy over a triangle mesh for closest-point
// queries: build O(m log m), query about O(log m). Keeps a reference to the
// mesh, which must outlive it.
class TriangleIndex {
 public:
  explicit TriangleIndex(const TriangleMesh& mesh);
  ~TriangleIndex();
  TriangleIndex(TriangleIndex&&) noexcept;
  // Closest point of the mesh to p; its triangle in *triangle if given.
  // `hint`, a triangle likely near p (e.g. the answer for a nearby point),
  // seeds the search bound so most of the tree is pruned at once; the
  // answer is exact either way. An out-of-range hint is ignored.
  Eigen::Vector3d closest(const Eigen::Vector3d& p, int* triangle = nullptr, int hint = -1) const;
  // Whether some point of the mesh lies within `radius` of p (closed ball):
  // the same answer as |closest(p) - p| <= radius, but the search starts
  // with the ball as its bound and stops at the first triangle inside it,
  // so a point near the surface costs one descent. O(log m) typical.
  bool within(const Eigen::Vector3d& p, double radius) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// For each point, whether some point of `surface` (its triangles) lies
// within `radius` of it: out[i] == TriangleIndex(surface).within(points[i],
// radius), exactly, without indexing the whole surface when most points are
// near it. A point with a vertex of the surface within radius is near; only
// the others are tested against the triangles that can reach them, which
// are indexed alone. The error-driven refit asks this of every input vertex
// against a PAM of 10x its triangles, where indexing the PAM cost more than
// the rest of the check. O(n + m) plus O(k log k) for the k triangles near
// the points left over; a non-positive or non-finite radius gives all false.
std::vector<bool> points_within(const TriangleMesh& surface, const std::vector<Eigen::Vector3d>& points,
                                double radius);

struct SurfaceDistance {
  double max = 0, rms = 0;  // absolute, in model units
};

// Two-sided distance between two triangle meshes: every vertex and face
// centroid of each measured to the other surface (closest point), max and
// RMS over both sides. Polls `ticker` (if any) as it goes. O((n + m) log(n + m)).
SurfaceDistance two_sided_distance(const TriangleMesh& a, const TriangleMesh& b,
                                   ProgressTicker* ticker = nullptr);

}  // namespace pam
