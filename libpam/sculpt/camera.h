// libpam/sculpt — what a touch screen gives the §6 tools: touch samples in
// screen space and the camera that maps the model to the screen.
#pragma once

#include "mesh/mesh.h"

#include <Eigen/Dense>

#include <array>
#include <span>
#include <vector>

namespace pam {

// One touch sample: pixels from the viewport's top-left corner, y down (the
// UIKit convention), and time in seconds.
struct TouchSample {
  double x = 0, y = 0, t = 0;
};

// A camera: view and projection matrices (row-major 4x4, the layout of
// pam_mesh_transform: p_clip = projection * view * p), and the viewport in
// pixels. Perspective and orthographic projections in either clip-depth
// convention (OpenGL's [-w, w] or Metal's [0, w]) work.
struct Camera {
  Eigen::Matrix4d view = Eigen::Matrix4d::Identity();
  Eigen::Matrix4d projection = Eigen::Matrix4d::Identity();
  double width = 1, height = 1;
};

// A camera from two row-major 4x4 arrays and a viewport. Checks everything
// first: throws NonFiniteError (an entry) or std::invalid_argument naming
// the problem (a viewport not positive, a view or projection matrix that is
// singular). O(1).
Camera make_camera(const std::array<double, 16>& view, const std::array<double, 16>& projection,
                   double width, double height);

// A ray in model space: origin and unit direction.
struct Ray {
  OpenMesh::Vec3d origin, direction;
};

// The ray through screen point (x, y): from the eye for a perspective
// camera, from the near plane along the view axis for an orthographic one.
// Throws NonFiniteError for a non-finite point. O(1).
Ray screen_ray(const Camera& camera, double x, double y);

// Screen position (pixels) and view depth (distance in front of the eye
// along the view axis) of a model-space point. O(1).
struct ScreenPoint {
  double x = 0, y = 0, depth = 0;
};
ScreenPoint project(const Camera& camera, const OpenMesh::Vec3d& p);

// The view direction (unit, model space, from the eye into the scene) and
// the eye position (for an orthographic camera a point on the view axis).
OpenMesh::Vec3d view_direction(const Camera& camera);
OpenMesh::Vec3d eye_position(const Camera& camera);

// The point where the ray through (x, y) meets the view plane (the plane
// perpendicular to the view direction) through `anchor`. O(1).
OpenMesh::Vec3d on_view_plane(const Camera& camera, double x, double y,
                              const OpenMesh::Vec3d& anchor);

// Checks touch samples: at least `min_count`, finite coordinates and times
// that never decrease. Throws NonFiniteError or std::invalid_argument naming
// the sample and `what` (e.g. "stroke"). O(n).
void check_samples(std::span<const TouchSample> samples, std::size_t min_count, const char* what);

}  // namespace pam
