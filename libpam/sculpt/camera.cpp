// libpam/sculpt — camera and touch input (§6: every tool starts from touch
// points on the screen).
#include "sculpt/camera.h"

#include "mesh/errors.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace pam {
namespace {

Eigen::Matrix4d row_major(const std::array<double, 16>& a) {
  Eigen::Matrix4d m;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) m(r, c) = a[std::size_t(4 * r + c)];
  return m;
}

bool invertible(const Eigen::Matrix4d& m) {
  // Rows scaled to unit length first, so the test does not depend on units.
  Eigen::Matrix4d n = m;
  for (int r = 0; r < 4; ++r) {
    const double len = n.row(r).norm();
    if (!(len > 0)) return false;
    n.row(r) /= len;
  }
  return std::abs(n.determinant()) > 1e-12;
}

bool perspective(const Camera& c) { return c.projection(3, 2) != 0 || c.projection(3, 3) == 0; }

OpenMesh::Vec3d unproject(const Camera& c, double xn, double yn, double zn) {
  const Eigen::Vector4d q = (c.projection * c.view).inverse() * Eigen::Vector4d(xn, yn, zn, 1);
  return OpenMesh::Vec3d(q[0] / q[3], q[1] / q[3], q[2] / q[3]);
}

// view_direction and eye_position from the inverse view matrix, so
// project() inverts it once per point, not twice.
OpenMesh::Vec3d view_direction_with(const Camera& c, const Eigen::Matrix4d& view_inverse) {
  // Depth grows away from the eye: along view-space z with the sign of the
  // clip w (perspective) or clip z (orthographic) it produces.
  const double s = perspective(c) ? c.projection(3, 2) : c.projection(2, 2);
  const Eigen::Vector3d f = view_inverse.topLeftCorner<3, 3>() * Eigen::Vector3d(0, 0, s < 0 ? -1.0 : 1.0);
  return OpenMesh::Vec3d(f[0], f[1], f[2]).normalized();
}

OpenMesh::Vec3d eye_position_with(const Eigen::Matrix4d& view_inverse) {
  const Eigen::Vector4d e = view_inverse * Eigen::Vector4d(0, 0, 0, 1);
  return OpenMesh::Vec3d(e[0] / e[3], e[1] / e[3], e[2] / e[3]);
}

}  // namespace

Camera make_camera(const std::array<double, 16>& view, const std::array<double, 16>& projection,
                   double width, double height) {
  for (std::size_t i = 0; i < 16; ++i) {
    if (!std::isfinite(view[i]))
      throw NonFiniteError("view matrix entry " + std::to_string(i) + " is not finite");
    if (!std::isfinite(projection[i]))
      throw NonFiniteError("projection matrix entry " + std::to_string(i) + " is not finite");
  }
  if (!(std::isfinite(width) && std::isfinite(height) && width > 0 && height > 0))
    throw std::invalid_argument("the viewport must have a positive width and height, got " +
                                std::to_string(width) + " x " + std::to_string(height));
  Camera c;
  c.view = row_major(view);
  c.projection = row_major(projection);
  c.width = width;
  c.height = height;
  if (!invertible(c.view)) throw std::invalid_argument("the view matrix is singular");
  if (!invertible(c.projection)) throw std::invalid_argument("the projection matrix is singular");
  return c;
}

OpenMesh::Vec3d view_direction(const Camera& c) { return view_direction_with(c, c.view.inverse()); }

OpenMesh::Vec3d eye_position(const Camera& c) { return eye_position_with(c.view.inverse()); }

Ray screen_ray(const Camera& c, double x, double y) {
  if (!std::isfinite(x) || !std::isfinite(y))
    throw NonFiniteError("screen point (" + std::to_string(x) + ", " + std::to_string(y) +
                         ") is not finite");
  const double xn = 2 * x / c.width - 1, yn = 1 - 2 * y / c.height;
  Ray r;
  if (perspective(c)) {
    r.origin = eye_position(c);
    r.direction = (unproject(c, xn, yn, 0.5) - r.origin).normalized();
  } else {
    r.direction = view_direction(c);
    r.origin = unproject(c, xn, yn, -1);
  }
  return r;
}

ScreenPoint project(const Camera& c, const OpenMesh::Vec3d& p) {
  const Eigen::Vector4d q = c.projection * c.view * Eigen::Vector4d(p[0], p[1], p[2], 1);
  ScreenPoint s;
  s.x = (q[0] / q[3] + 1) * 0.5 * c.width;
  s.y = (1 - q[1] / q[3]) * 0.5 * c.height;
  const Eigen::Matrix4d view_inverse = c.view.inverse();
  s.depth = OpenMesh::dot(p - eye_position_with(view_inverse), view_direction_with(c, view_inverse));
  return s;
}

OpenMesh::Vec3d on_view_plane(const Camera& c, double x, double y, const OpenMesh::Vec3d& anchor) {
  const Ray r = screen_ray(c, x, y);
  const OpenMesh::Vec3d f = view_direction(c);
  const double t = OpenMesh::dot(anchor - r.origin, f) / OpenMesh::dot(r.direction, f);
  return r.origin + t * r.direction;
}

void check_samples(std::span<const TouchSample> s, std::size_t min_count, const char* what) {
  if (s.size() < min_count)
    throw std::invalid_argument(std::string("the ") + what + " has " + std::to_string(s.size()) +
                                " samples; at least " + std::to_string(min_count) + " are needed");
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (!std::isfinite(s[i].x) || !std::isfinite(s[i].y) || !std::isfinite(s[i].t))
      throw NonFiniteError(std::string("sample ") + std::to_string(i) + " of the " + what +
                           " is not finite");
    if (i > 0 && s[i].t < s[i - 1].t)
      throw std::invalid_argument(std::string("sample ") + std::to_string(i) + " of the " + what +
                                  " is earlier than the one before it");
  }
}

}  // namespace pam
