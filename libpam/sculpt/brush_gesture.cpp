// libpam/sculpt — sculpt and smooth brush gestures (§6 "Sculpting and
// Smoothing").
#include "sculpt/brush_gesture.h"

#include "mesh/errors.h"
#include "sculpt/pick.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace pam {
namespace {

using Vec = OpenMesh::Vec3d;

// Taubin's λ|μ smoothing (pass band k = 0.1): the μ step undoes the
// shrinking of the λ step, so smoothing keeps the volume.
constexpr double kTaubinLambda = 0.6307, kTaubinMu = -0.6732;

}  // namespace

bool BrushGesture::collect(const Mesh& mesh, std::uint32_t centre, double radius, std::uint32_t gen,
                           std::uint32_t avoid, std::vector<std::uint32_t>& ids, std::vector<Vec>& pos,
                           std::vector<Vec>* normals) {
  // Breadth-first over the mesh edges while within reach: rib edges follow
  // the touched loop, spine edges step to the neighbouring loops, so the
  // cost is O(affected · valence) on flat arrays (the marks are kept
  // between gestures, so no O(V) clearing). The same walk round each
  // vertex sums its corners' area vectors: its normal, with no second
  // pass over the faces.
  const PolyMesh& m = mesh.poly();
  const Vec pc = m.point(VH(int(centre)));
  const double r2 = radius * radius;
  const std::size_t first = ids.size();
  if (mark_[centre] == avoid) return false;
  mark_[centre] = gen, local_[centre] = std::uint32_t(ids.size());
  ids.push_back(centre), pos.push_back(pc);
  for (std::size_t i = first; i < ids.size(); ++i) {
    const HH h0 = m.halfedge_handle(VH(int(ids[i])));
    const Vec pv = pos[i];
    Vec normal(0, 0, 0);
    for (HH h = h0; h.is_valid();) {
      const VH w = m.to_vertex_handle(h);
      const std::uint32_t id = std::uint32_t(w.idx());
      const Vec& p = m.point(w);
      const HH back = m.opposite_halfedge_handle(h);
      h = m.next_halfedge_handle(back);  // the next outgoing half-edge, clockwise
      // The corner of face(back) at the vertex, between w and the next
      // neighbour: its area vector (the face runs w -> v -> next).
      if (normals && m.face_handle(back).is_valid())
        normal += OpenMesh::cross(m.point(m.to_vertex_handle(h)) - pv, p - pv);
      if (mark_[id] != gen && (p - pc).sqrnorm() < r2) {
        if (mark_[id] == avoid) return false;
        mark_[id] = gen, local_[id] = std::uint32_t(ids.size());
        ids.push_back(id), pos.push_back(p);
      }
      if (h == h0) break;
    }
    if (normals) {
      const double len = normal.norm();
      normals->push_back(len > 0 ? normal / len : Vec(0, 0, 0));
    }
  }
  return true;
}

void BrushGesture::begin(Mesh& mesh, std::uint32_t centre, double radius, const BrushOptions& options) {
  if (active()) throw std::logic_error("a brush gesture is already active; end or cancel it first");
  if (centre >= mesh.n_vertices())
    throw OutOfRangeError("brush centre vertex " + std::to_string(centre) + " is out of range (" +
                          std::to_string(mesh.n_vertices()) + " vertices)");
  if (!(std::isfinite(radius) && radius > 0))
    throw std::invalid_argument("brush radius must be positive and finite, got " + std::to_string(radius));
  if (!(options.pat_fraction > 0 && options.pat_fraction <= 1))
    throw std::invalid_argument("brush pat_fraction must lie in (0, 1], got " + std::to_string(options.pat_fraction));
  const std::optional<MirrorPlane> plane =
      options.mirror ? std::optional<MirrorPlane>(checked_plane(*options.mirror)) : std::nullopt;
  const PolyMesh& m = mesh.poly();
  if (is_pole(mesh, VH(int(centre))))
    throw std::invalid_argument("brush centre vertex " + std::to_string(centre) + " is a pole; touch a rib loop");
  std::optional<std::uint32_t> twin;
  if (plane) twin = nearest_vertex(mesh, reflect_point(*plane, m.point(VH(int(centre)))));

  if (local_.size() < mesh.n_vertices()) local_.resize(mesh.n_vertices(), 0);
  const std::uint32_t gen = mark_.next(mesh.n_vertices());
  // Nothing throws from here on: reuse the last gesture's arrays.
  std::vector<std::uint32_t> ids;
  std::vector<Vec> pos;
  capture_.recycle(ids, pos);
  ids.reserve(reserve_), pos.reserve(reserve_);
  const bool displace = options.mode == BrushMode::Displace;
  std::vector<Vec>& dir = direction_;
  dir.clear();
  collect(mesh, centre, radius, gen, gen, ids, pos, displace ? &dir : nullptr);
  std::size_t twin_begin = ids.size();
  std::uint32_t twin_gen = gen;
  if (twin) {
    twin_gen = mark_.next(mesh.n_vertices());
    if (!collect(mesh, *twin, radius, twin_gen, gen, ids, pos, displace ? &dir : nullptr)) {
      ids.resize(twin_begin), pos.resize(twin_begin), dir.resize(displace ? twin_begin : 0);
      twin_gen = gen;
    }
  }
  auto inside = [&](std::uint32_t v) { return mark_[v] == gen || mark_[v] == twin_gen; };
  const std::size_t n = ids.size();
  std::vector<double>& weight = weight_;
  weight.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const Vec& pc = pos[k < twin_begin ? 0 : twin_begin];
    const double x2 = (pos[k] - pc).sqrnorm() / (radius * radius);
    weight[k] = (1 - x2) * (1 - x2);
  }
  if (!displace) {
    // Neighbours (rib ones for SmoothRibs: two on a simple loop, more at a
    // junction, none at a pole) as local indices, or positions held fixed
    // outside the brush.
    const bool ribs_only = options.mode == BrushMode::SmoothRibs;
    const EdgeKind* kinds = mesh.kinds();
    std::vector<std::uint32_t> start{0};
    std::vector<std::int64_t> nb;  // >= 0 local index, < 0: -(vertex id) - 1 (fixed)
    nb.reserve(5 * n);
    for (std::size_t k = 0; k < n; ++k) {
      const HH h0 = m.halfedge_handle(VH(int(ids[k])));
      for (HH h = h0; h.is_valid();) {
        if (!ribs_only || kinds[h.idx() >> 1] == EdgeKind::Rib) {
          const std::uint32_t to = std::uint32_t(m.to_vertex_handle(h).idx());
          nb.push_back(inside(to) ? std::int64_t(local_[to]) : -std::int64_t(to) - 1);
        }
        h = m.next_halfedge_handle(m.opposite_halfedge_handle(h));
        if (h == h0) break;
      }
      start.push_back(std::uint32_t(nb.size()));
    }
    std::vector<Vec> cur = pos, next(n);
    auto step = [&](double lambda) {
      for (std::size_t k = 0; k < n; ++k) {
        if (start[k + 1] == start[k]) {
          next[k] = cur[k];
          continue;
        }
        Vec s(0, 0, 0);
        for (std::uint32_t j = start[k]; j < start[k + 1]; ++j)
          s += nb[j] >= 0 ? cur[std::size_t(nb[j])] : m.point(VH(int(-nb[j] - 1)));
        const Vec mean = s / double(start[k + 1] - start[k]);
        next[k] = cur[k] + lambda * (mean - cur[k]);
      }
      std::swap(cur, next);
    };
    for (std::uint32_t it = 0; it < std::max<std::uint32_t>(1, options.smooth_iterations); ++it) {
      if (ribs_only) {
        step(1.0);
      } else {
        step(kTaubinLambda);
        step(kTaubinMu);
      }
    }
    dir.resize(n);
    for (std::size_t k = 0; k < n; ++k) dir[k] = cur[k] - pos[k];
  }
  reserve_ = std::max(reserve_, ids.size());
  mode_ = options.mode;
  twin_begin_ = twin_gen != gen ? twin_begin : weight_.size();
  capture_.start(mesh, std::move(ids), std::move(pos));
}

void BrushGesture::begin(Mesh& mesh, PickIndex& index, const Camera& camera, TouchSample touch,
                         double radius_pixels, const BrushOptions& options) {
  if (active()) throw std::logic_error("a brush gesture is already active; end or cancel it first");
  const Camera checked = checked_camera(camera);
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
  Mesh& mesh = capture_.live("BrushGesture::update");
  if (!std::isfinite(amount)) throw NonFiniteError("brush amount is not finite");
  PolyMesh& m = mesh.poly();
  const std::vector<std::uint32_t>& ids = capture_.ids();
  const std::vector<Vec>& pos = capture_.begin_pos();
  for (std::size_t k = 0; k < ids.size(); ++k)
    m.point(VH(int(ids[k]))) = pos[k] + (amount * weight_[k]) * direction_[k];
  capture_.wrote();
}

void BrushGesture::end(Journal& journal) { capture_.end(journal, mode_ == BrushMode::Displace ? "sculpt" : "smooth"); }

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

void PatGesture::begin(Mesh& mesh, PickIndex& index, const Camera& camera, TouchSample tap, double radius_pixels,
                       const BrushOptions& options) {
  if (brush_.active()) throw std::logic_error("a pat gesture is already active; end or cancel it first");
  BrushOptions o = options;
  if (o.mode == BrushMode::Displace) o.mode = BrushMode::Smooth;
  brush_.begin(mesh, index, camera, tap, radius_pixels, o);  // checks pat_fraction too
  fraction_ = o.pat_fraction;
}

double PatGesture::amount_for(std::uint32_t pats) const {
  if (!brush_.active()) throw std::logic_error("PatGesture without begin");
  return 1 - std::pow(1 - fraction_, double(pats));
}

void PatGesture::update(std::uint32_t pats) { brush_.update(amount_for(pats)); }

}  // namespace pam
