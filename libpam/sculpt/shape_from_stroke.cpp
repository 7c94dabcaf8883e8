// libpam/sculpt — shape from a two-finger stroke (§6 "Initial shape
// creation": "We extract a skeletal curve in the view plane by averaging and
// smoothing the two finger strokes ... The diameter is determined by the
// distance between the corresponding touch points").
#include "sculpt/shape_from_stroke.h"

#include "mesh/errors.h"
#include "sculpt/sweep_tube.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace pam {
namespace {

using Vec = OpenMesh::Vec3d;

// Position along a touch track at arc-length fraction a in [0, 1] (screen).
std::array<double, 2> along(std::span<const TouchSample> s, const std::vector<double>& cum, double a) {
  const double target = a * cum.back();
  std::size_t i = 1;
  while (i + 1 < s.size() && cum[i] < target) ++i;
  const double l = cum[i] - cum[i - 1];
  const double w = l > 0 ? std::clamp((target - cum[i - 1]) / l, 0.0, 1.0) : 0.0;
  return {(1 - w) * s[i - 1].x + w * s[i].x, (1 - w) * s[i - 1].y + w * s[i].y};
}

std::vector<double> cumulative(std::span<const TouchSample> s) {
  std::vector<double> c(s.size(), 0);
  for (std::size_t i = 1; i < s.size(); ++i)
    c[i] = c[i - 1] + std::hypot(s[i].x - s[i - 1].x, s[i].y - s[i - 1].y);
  return c;
}

}  // namespace

ShapeResult create_shape(Mesh& mesh, Journal* journal, std::span<const Vec> curve,
                         std::span<const double> radii, const ShapeOptions& o) {
  if (curve.size() < 2) throw std::invalid_argument("a shape's curve needs at least 2 points");
  if (radii.size() != curve.size())
    throw std::invalid_argument("a shape's curve has " + std::to_string(curve.size()) + " points but " +
                                std::to_string(radii.size()) + " radii");
  for (std::size_t i = 0; i < curve.size(); ++i) {
    if (!std::isfinite(curve[i][0]) || !std::isfinite(curve[i][1]) || !std::isfinite(curve[i][2]) ||
        !std::isfinite(radii[i]))
      throw NonFiniteError("curve point " + std::to_string(i) + " is not finite");
    if (!(radii[i] > 0))
      throw std::invalid_argument("radius " + std::to_string(i) + " is not positive (" +
                                  std::to_string(radii[i]) + ")");
  }
  if (o.spines < 3 || o.spines > 100000)
    throw std::invalid_argument("spines must be at least 3, got " + std::to_string(o.spines));
  if (!(o.loop_spacing >= 0) || !std::isfinite(o.loop_spacing))
    throw std::invalid_argument("the loop spacing must be 0 or positive");
  double mean_r = 0;
  for (double r : radii) mean_r += r;
  mean_r /= double(radii.size());
  const double spacing = o.loop_spacing > 0 ? o.loop_spacing : 2 * M_PI * mean_r / double(o.spines);
  std::vector<double> r;
  std::vector<Vec> c = resample_polyline(curve, radii, spacing, &r);
  if (c.size() < 3) {  // at least one loop between the two poles
    c = {curve.front(), 0.5 * (curve.front() + curve.back()), curve.back()};
    r = {radii.front(), 0.5 * (radii.front() + radii.back()), radii.back()};
  }
  const std::size_t n = c.size();
  const TubeLoops loops = [&] {
    TubeLoops t = sweep_circles(std::span<const Vec>(c).subspan(1, n - 2),
                                std::span<const double>(r).subspan(1, n - 2), o.spines);
    t.start_pole = c.front();
    t.end_pole = c.back();
    return t;
  }();
  ShapeResult out;
  out.first_face = std::uint32_t(mesh.n_faces());
  out.first_vertex = append_tube(mesh, journal, loops);
  out.vertex_count = std::uint32_t(mesh.n_vertices()) - out.first_vertex;
  out.face_count = std::uint32_t(mesh.n_faces()) - out.first_face;
  out.start_pole = out.first_vertex + out.vertex_count - 2;
  out.end_pole = out.first_vertex + out.vertex_count - 1;
  return out;
}

ShapeResult create_shape_from_touches(Mesh& mesh, Journal* journal, const Camera& camera,
                                      std::span<const TouchSample> a, std::span<const TouchSample> b,
                                      double depth, const ShapeOptions& o) {
  check_samples(a, 2, "first finger's track");
  check_samples(b, 2, "second finger's track");
  if (!std::isfinite(depth)) throw NonFiniteError("the depth is not finite");
  const std::vector<double> ca = cumulative(a), cb = cumulative(b);
  if (!(ca.back() > 0) && !(cb.back() > 0))
    throw std::invalid_argument("the two finger tracks do not move; a shape needs a stroke");
  // The view plane: perpendicular to the view direction at `depth`.
  const Vec f = view_direction(camera), eye = eye_position(camera);
  const double d = depth > 0 ? depth : OpenMesh::dot(Vec(0, 0, 0) - eye, f);
  if (!(d > 0)) throw std::invalid_argument("the view plane lies behind the camera");
  const Vec anchor = eye + d * f;
  const std::size_t samples = std::max<std::size_t>(16, std::max(a.size(), b.size()));
  std::vector<Vec> centre(samples);
  std::vector<double> radius(samples);
  for (std::size_t i = 0; i < samples; ++i) {
    const double t = double(i) / double(samples - 1);
    const auto pa = along(a, ca, t), pb = along(b, cb, t);
    const Vec qa = on_view_plane(camera, pa[0], pa[1], anchor);
    const Vec qb = on_view_plane(camera, pb[0], pb[1], anchor);
    centre[i] = 0.5 * (qa + qb);
    radius[i] = 0.5 * (qa - qb).norm();
  }
  smooth_polyline(centre, o.smoothing_rounds);
  // Radii smoothed alike, so a jittery finger distance does not ripple.
  for (int k = 0; k < o.smoothing_rounds; ++k) {
    std::vector<double> q = radius;
    for (std::size_t i = 1; i + 1 < samples; ++i) q[i] = 0.5 * radius[i] + 0.25 * (radius[i - 1] + radius[i + 1]);
    radius.swap(q);
  }
  for (std::size_t i = 0; i < samples; ++i)
    if (!(radius[i] > 0))
      throw std::invalid_argument("the fingers touch at sample " + std::to_string(i) +
                                  "; a shape needs two fingers apart");
  return create_shape(mesh, journal, centre, radius, o);
}

}  // namespace pam
