// libpam/sculpt — two-finger sculpt dispatch (§6 "Sculpting and
// Smoothing").
#include "sculpt/sculpt_touch_gesture.h"

#include "mesh/errors.h"
#include "sculpt/gesture_capture.h"
#include "sculpt/pick.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace pam {

void SculptTouchGesture::begin(Mesh& mesh, PickIndex& index, const Camera& camera, TouchSample a0, TouchSample b0,
                               const SculptTouchOptions& options) {
  if (active()) throw std::logic_error("a sculpt gesture is already active; end or cancel it first");
  const Camera cam = checked_camera(camera);
  if (!(std::isfinite(a0.x) && std::isfinite(a0.y) && std::isfinite(b0.x) && std::isfinite(b0.y)))
    throw NonFiniteError("a sculpt touch sample is not finite");
  const double spread = std::hypot(b0.x - a0.x, b0.y - a0.y);
  if (!(spread >= 1))
    throw std::invalid_argument("the two fingers of the sculpt gesture must be at least a pixel apart");
  if (!(std::isfinite(options.contour_pick_pixels) && options.contour_pick_pixels >= 0))
    throw std::invalid_argument("contour_pick_pixels must be finite and not negative");
  index.sync(mesh);
  const bool on_a = pick_surface(mesh, index, cam, a0.x, a0.y).has_value();
  const bool on_b = pick_surface(mesh, index, cam, b0.x, b0.y).has_value();
  if (on_a && on_b) {
    brush_.begin(mesh, index, cam, a0, b0, options.brush);
    kind_ = SculptKind::Bump;
    spread0_pixels_ = spread;
    return;
  }
  std::uint32_t centre = 0;
  OpenMesh::Vec3d side(0, 0, 0);
  if (!on_a && !on_b) {
    const double mx = 0.5 * (a0.x + b0.x), my = 0.5 * (a0.y + b0.y);
    const double reach = options.contour_pick_pixels > 0 ? options.contour_pick_pixels : spread;
    const auto v = pick_vertex(mesh, index, cam, mx, my, reach);
    if (!v)
      throw std::domain_error("no visible vertex within " + std::to_string(reach) +
                              " pixels of the contour fingers' midpoint");
    centre = v->vertex;
  } else {
    const TouchSample in = on_a ? a0 : b0, out = on_a ? b0 : a0;
    const auto v = pick_vertex(mesh, index, cam, in.x, in.y, options.contour.pick_pixels);
    if (!v) throw std::domain_error("no visible vertex under the contour's model finger");
    centre = v->vertex;
    const OpenMesh::Vec3d p = mesh.point(VH(int(centre)));
    side = on_view_plane(cam, out.x, out.y, p) - on_view_plane(cam, in.x, in.y, p);
  }
  const OpenMesh::Vec3d p = mesh.point(VH(int(centre)));
  const OpenMesh::Vec3d axis = on_view_plane(cam, b0.x, b0.y, p) - on_view_plane(cam, a0.x, a0.y, p);
  contour_.begin(mesh, centre, side, axis, options.contour);
  kind_ = on_a || on_b ? SculptKind::ContourOneSide : SculptKind::Contour;
  spread0_pixels_ = spread;
}

double SculptTouchGesture::scale_for(TouchSample a, TouchSample b) const {
  if (!active()) throw std::logic_error("SculptTouchGesture without begin");
  if (!(std::isfinite(a.x) && std::isfinite(a.y) && std::isfinite(b.x) && std::isfinite(b.y)))
    throw NonFiniteError("a sculpt touch sample is not finite");
  return std::hypot(b.x - a.x, b.y - a.y) / spread0_pixels_;
}

void SculptTouchGesture::update(TouchSample a, TouchSample b) {
  if (!active()) throw std::logic_error("SculptTouchGesture::update without begin");
  if (kind_ == SculptKind::Bump)
    brush_.update(a, b);
  else
    contour_.update(scale_for(a, b));
}

void SculptTouchGesture::end(Journal& journal) {
  if (kind_ == SculptKind::Bump)
    brush_.end(journal);
  else
    contour_.end(journal);
}

void SculptTouchGesture::cancel() {
  brush_.cancel();
  contour_.cancel();
}

bool SculptTouchGesture::active() const { return brush_.brush().active() || contour_.active(); }

// The two tools' stamps only grow and only the current one's changes, so
// their sum is one stamp that grows across gestures of either kind.
std::uint64_t SculptTouchGesture::stamp() const { return brush_.brush().stamp() + contour_.stamp(); }

std::span<const std::uint32_t> SculptTouchGesture::changed_since(std::uint64_t stamp) const {
  const std::uint64_t other = kind_ == SculptKind::Bump ? contour_.stamp() : brush_.brush().stamp();
  const std::uint64_t local = stamp > other ? stamp - other : 0;
  return kind_ == SculptKind::Bump ? brush_.brush().changed_since(local) : contour_.changed_since(local);
}

std::span<const std::uint32_t> SculptTouchGesture::affected() const {
  return kind_ == SculptKind::Bump ? brush_.brush().affected() : contour_.affected();
}

}  // namespace pam
