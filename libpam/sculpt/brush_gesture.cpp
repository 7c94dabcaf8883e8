// libpam/sculpt — sculpt and smooth brush gestures (§6 "Sculpting and
// Smoothing").
#include "sculpt/brush_gesture.h"

#include "mesh/errors.h"
#include "mesh/normals.h"
#include "sculpt/pick.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <unordered_map>

namespace pam {
namespace {

using Vec = OpenMesh::Vec3d;

}  // namespace

void BrushGesture::begin(Mesh& mesh, std::uint32_t centre, double radius, const BrushOptions& options) {
  if (active()) throw std::logic_error("a brush gesture is already active; end or cancel it first");
  if (centre >= mesh.n_vertices())
    throw OutOfRangeError("brush centre vertex " + std::to_string(centre) + " is out of range (" +
                          std::to_string(mesh.n_vertices()) + " vertices)");
  if (!(std::isfinite(radius) && radius > 0))
    throw std::invalid_argument("brush radius must be positive and finite, got " + std::to_string(radius));
  const PolyMesh& m = mesh.poly();
  const VH c{int(centre)};
  if (is_pole(mesh, c))
    throw std::invalid_argument("brush centre vertex " + std::to_string(centre) + " is a pole; touch a rib loop");
  // Walk the rib and spine edges out from the centre while within reach:
  // along a rib the walk follows the touched loop, along a spine it steps
  // to the neighbouring loops, so the loops nearest the touch are found
  // first and the cost is O(affected · valence).
  const Vec pc = m.point(c);
  std::vector<std::uint32_t> ids{centre};
  std::unordered_map<std::uint32_t, std::uint32_t> local{{centre, 0}};
  for (std::size_t i = 0; i < ids.size(); ++i)
    for (VH w : m.vv_range(VH(int(ids[i])))) {
      const std::uint32_t id = std::uint32_t(w.idx());
      if (local.count(id) || (m.point(w) - pc).norm() >= radius) continue;
      local.emplace(id, std::uint32_t(ids.size()));
      ids.push_back(id);
    }
  const std::size_t n = ids.size();
  std::vector<double> weight(n);
  std::vector<Vec> pos(n), dir(n, Vec(0, 0, 0));
  for (std::size_t k = 0; k < n; ++k) {
    pos[k] = m.point(VH(int(ids[k])));
    const double x = (pos[k] - pc).norm() / radius;
    weight[k] = (1 - x * x) * (1 - x * x);
  }
  if (options.mode == BrushMode::Displace) {
    for (std::size_t k = 0; k < n; ++k) dir[k] = vertex_normal(mesh, VH(int(ids[k])));
  } else {
    // Rib neighbours (two on a simple loop, more at a junction; none at a
    // pole) as local indices, or positions held fixed outside the brush.
    std::vector<std::uint32_t> start{0};
    std::vector<std::int64_t> nb;  // >= 0 local index, < 0: -(vertex id) - 1 (fixed)
    for (std::size_t k = 0; k < n; ++k) {
      for (HH h : m.voh_range(VH(int(ids[k])))) {
        if (mesh.kind(h) != EdgeKind::Rib) continue;
        const std::uint32_t to = std::uint32_t(m.to_vertex_handle(h).idx());
        const auto it = local.find(to);
        nb.push_back(it != local.end() ? std::int64_t(it->second) : -std::int64_t(to) - 1);
      }
      start.push_back(std::uint32_t(nb.size()));
    }
    std::vector<Vec> cur = pos, next(n);
    for (std::uint32_t it = 0; it < std::max<std::uint32_t>(1, options.smooth_iterations); ++it) {
      for (std::size_t k = 0; k < n; ++k) {
        if (start[k + 1] == start[k]) {
          next[k] = cur[k];
          continue;
        }
        Vec s(0, 0, 0);
        for (std::uint32_t j = start[k]; j < start[k + 1]; ++j)
          s += nb[j] >= 0 ? cur[std::size_t(nb[j])] : m.point(VH(int(-nb[j] - 1)));
        next[k] = s / double(start[k + 1] - start[k]);
      }
      std::swap(cur, next);
    }
    for (std::size_t k = 0; k < n; ++k) dir[k] = cur[k] - pos[k];
  }
  mode_ = options.mode;
  ids_ = std::move(ids);
  weight_ = std::move(weight);
  begin_pos_ = std::move(pos);
  direction_ = std::move(dir);
  written_stamp_ = stamp_;
  topology_revision_ = mesh.topology_revision();
  mesh_ = &mesh;
}

void BrushGesture::begin(Mesh& mesh, PickIndex& index, const Camera& camera, TouchSample touch,
                         double radius_pixels, const BrushOptions& options) {
  if (active()) throw std::logic_error("a brush gesture is already active; end or cancel it first");
  std::array<double, 16> view{}, projection{};
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c)
      view[std::size_t(4 * r + c)] = camera.view(r, c), projection[std::size_t(4 * r + c)] = camera.projection(r, c);
  const Camera checked = make_camera(view, projection, camera.width, camera.height);
  if (!(std::isfinite(touch.x) && std::isfinite(touch.y)))
    throw NonFiniteError("the brush touch is not finite");
  if (!(std::isfinite(radius_pixels) && radius_pixels > 0))
    throw std::invalid_argument("the brush radius in pixels must be positive and finite");
  index.sync(mesh);
  const auto v = pick_vertex(mesh, index, checked, touch.x, touch.y, options.pick_pixels);
  if (!v) throw std::domain_error("no visible vertex under the brush touch");
  const Vec p = mesh.point(VH(int(v->vertex)));
  const double radius = (on_view_plane(checked, touch.x + radius_pixels, touch.y, p) -
                         on_view_plane(checked, touch.x, touch.y, p)).norm();
  begin(mesh, v->vertex, radius, options);
}

void BrushGesture::update(double amount) {
  if (!active()) throw std::logic_error("BrushGesture::update without begin");
  if (mesh_->topology_revision() != topology_revision_)
    throw std::logic_error("the mesh's connectivity changed during the brush gesture");
  if (!std::isfinite(amount)) throw NonFiniteError("brush amount is not finite");
  PolyMesh& m = mesh_->poly();
  for (std::size_t k = 0; k < ids_.size(); ++k)
    m.point(VH(int(ids_[k]))) = begin_pos_[k] + (amount * weight_[k]) * direction_[k];
  mesh_->positions_changed();
  written_stamp_ = ++stamp_;
}

void BrushGesture::write_begin_positions() {
  PolyMesh& m = mesh_->poly();
  for (std::size_t k = 0; k < ids_.size(); ++k) m.point(VH(int(ids_[k]))) = begin_pos_[k];
  mesh_->positions_changed();
}

void BrushGesture::end(Journal& journal) {
  if (!active()) throw std::logic_error("BrushGesture::end without begin");
  if (mesh_->topology_revision() != topology_revision_)
    throw std::logic_error("the mesh's connectivity changed during the gesture; cancel it");
  PolyMesh& m = mesh_->poly();
  std::vector<Vec> final_pos(ids_.size());
  for (std::size_t k = 0; k < ids_.size(); ++k) final_pos[k] = m.point(VH(int(ids_[k])));
  write_begin_positions();
  auto write_final = [&] {
    for (std::size_t k = 0; k < ids_.size(); ++k) m.point(VH(int(ids_[k]))) = final_pos[k];
    mesh_->positions_changed();
  };
  try {
    journal.record_move(*mesh_, mode_ == BrushMode::Displace ? "sculpt" : "smooth", ids_);
  } catch (...) {
    write_final();
    throw;
  }
  write_final();
  mesh_ = nullptr;
}

void BrushGesture::cancel() {
  if (!active()) return;
  if (mesh_->topology_revision() != topology_revision_) {  // another mesh now: drop only
    mesh_ = nullptr;
    return;
  }
  write_begin_positions();
  written_stamp_ = ++stamp_;
  mesh_ = nullptr;
}

std::span<const std::uint32_t> BrushGesture::changed_since(std::uint64_t stamp) const {
  if (stamp < written_stamp_) return ids_;
  return {};
}

void BrushTouchGesture::begin(Mesh& mesh, PickIndex& index, const Camera& camera, TouchSample a0, TouchSample b0,
                              const BrushOptions& options) {
  if (brush_.active()) throw std::logic_error("a brush gesture is already active; end or cancel it first");
  if (!(std::isfinite(a0.x) && std::isfinite(a0.y) && std::isfinite(b0.x) && std::isfinite(b0.y)))
    throw NonFiniteError("a brush touch sample is not finite");
  const double spread = std::hypot(b0.x - a0.x, b0.y - a0.y);
  if (!(spread >= 1)) throw std::invalid_argument("the two fingers of the brush must be at least a pixel apart");
  const TouchSample mid{0.5 * (a0.x + b0.x), 0.5 * (a0.y + b0.y), 0};
  brush_.begin(mesh, index, camera, mid, spread, options);
  // The scale on the view plane through the centre (the camera was checked).
  const Vec p = mesh.point(VH(int(brush_.affected()[0])));
  model_per_pixel_ = (on_view_plane(camera, mid.x + 1, mid.y, p) - on_view_plane(camera, mid.x, mid.y, p)).norm();
  spread0_pixels_ = spread;
  mode_ = options.mode;
  a0_ = a0, b0_ = b0;
}

double BrushTouchGesture::amount_for(TouchSample a, TouchSample b) const {
  if (!brush_.active()) throw std::logic_error("BrushTouchGesture without begin");
  if (!(std::isfinite(a.x) && std::isfinite(a.y) && std::isfinite(b.x) && std::isfinite(b.y)))
    throw NonFiniteError("a brush touch sample is not finite");
  const double change = spread0_pixels_ - std::hypot(b.x - a.x, b.y - a.y);  // > 0: gathered
  if (mode_ == BrushMode::Displace) return change * model_per_pixel_;
  return std::min(1.0, std::abs(change) / spread0_pixels_);
}

void BrushTouchGesture::update(TouchSample a, TouchSample b) { brush_.update(amount_for(a, b)); }

}  // namespace pam
