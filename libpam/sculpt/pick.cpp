// libpam/sculpt — picking. The paper maps "the first touch point ... to the
// closest projected vertex v (not a pole)" (§6, branch creation); visibility
// keeps a touch from grabbing a vertex on the far side of the model.
#include "sculpt/pick.h"

#include "mesh/errors.h"
#include "mesh/normals.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <unordered_set>
#include <utility>
#include <vector>

namespace pam {
namespace {

// Pixel distances from one touch: the camera's products once per pick, not
// once per vertex (project() inverts the view matrix for every point).
class ScreenDistances {
 public:
  ScreenDistances(const Camera& camera, double x, double y)
      : camera_(camera), pv_(camera.projection * camera.view), eye_(eye_position(camera)),
        forward_(view_direction(camera)), x_(x), y_(y) {}
  // Infinite behind the eye.
  double operator()(const OpenMesh::Vec3d& p) const {
    const Eigen::Vector4d q = pv_ * Eigen::Vector4d(p[0], p[1], p[2], 1);
    if (!(OpenMesh::dot(p - eye_, forward_) > 0) || !(q[3] != 0))
      return std::numeric_limits<double>::infinity();
    return std::hypot((q[0] / q[3] + 1) * 0.5 * camera_.width - x_,
                      (1 - q[1] / q[3]) * 0.5 * camera_.height - y_);
  }
  const OpenMesh::Vec3d& eye() const { return eye_; }
  const OpenMesh::Vec3d& forward() const { return forward_; }

 private:
  const Camera& camera_;
  Eigen::Matrix4d pv_;
  OpenMesh::Vec3d eye_, forward_;
  double x_, y_;
};

}  // namespace

bool is_pole(const Mesh& mesh, VH v) {
  const PolyMesh& m = mesh.poly();
  bool any = false;
  for (HH h : m.voh_range(v)) {
    if (mesh.kind(h) != EdgeKind::Spine) return false;
    any = true;
  }
  return any;
}

bool vertex_visible(const Mesh& mesh, const PickIndex& index, const Camera& camera, VH v, double min_cos) {
  const OpenMesh::Vec3d p = mesh.point(v);
  const OpenMesh::Vec3d n = vertex_normal(mesh, v);
  const bool persp = camera.projection(3, 2) != 0 || camera.projection(3, 3) == 0;
  const OpenMesh::Vec3d to_eye = persp ? eye_position(camera) - p : -view_direction(camera);
  if (OpenMesh::dot(n, to_eye) <= min_cos * to_eye.norm()) return false;
  if (persp) return !index.occluded(mesh, p, eye_position(camera));
  // Orthographic: a segment back along the view axis, past the model.
  const double reach = 1e6 * (1 + p.norm());
  return !index.occluded(mesh, p, p + reach * to_eye.normalized());
}

std::optional<RayHit> pick_surface(const Mesh& mesh, const PickIndex& index, const Camera& camera,
                                   double x, double y) {
  return index.cast(mesh, screen_ray(camera, x, y));
}

std::optional<VertexPick> pick_vertex(const Mesh& mesh, const PickIndex& index, const Camera& camera,
                                      double x, double y, double max_pixels) {
  const PolyMesh& m = mesh.poly();
  const Ray ray = screen_ray(camera, x, y);
  const ScreenDistances pixels(camera, x, y);
  const OpenMesh::Vec3d &eye = pixels.eye(), &forward = pixels.forward();
  const bool persp = camera.projection(3, 2) != 0 || camera.projection(3, 3) == 0;
  auto facing = [&](VH v) {
    const OpenMesh::Vec3d to_eye = persp ? eye - m.point(v) : -forward;
    return OpenMesh::dot(vertex_normal(mesh, v), to_eye) > 0;
  };
  std::vector<std::pair<double, VH>> near;
  if (const auto hit = index.cast(mesh, ray)) {
    // Usually enough: from the hit face's nearest corner, step to closer
    // front-facing neighbours on screen (a few steps).
    VH cur;
    double d = std::numeric_limits<double>::infinity();
    for (std::uint32_t c = 0; c < hit->corner_count; ++c) {
      const VH v(int(hit->corners[c]));
      const double dv = pixels(m.point(v));
      if (dv < d && !is_pole(mesh, v) && facing(v)) d = dv, cur = v;
    }
    for (bool moved = cur.is_valid(); moved;) {
      moved = false;
      for (VH w : m.vv_range(cur)) {
        const double dw = pixels(m.point(w));
        if (dw < d && !is_pole(mesh, w) && facing(w)) d = dw, cur = w, moved = true;
      }
    }
    if (cur.is_valid() && d <= max_pixels && vertex_visible(mesh, index, camera, cur))
      return VertexPick{std::uint32_t(cur.idx()), d};
    // Otherwise: the front-facing vertices within the radius connected to the hit face
    // (a local flood on the surface: O(vertices under the touch)), nearest
    // first; the first that is not occluded wins.
    std::vector<VH> stack;
    std::unordered_set<int> seen;
    auto visit = [&](VH v, bool seed) {
      if (!seen.insert(v.idx()).second) return;
      const double d = pixels(m.point(v));
      if (d > max_pixels && !seed) return;
      if (!facing(v)) return;
      if (d <= max_pixels && !is_pole(mesh, v)) near.emplace_back(d, v);
      stack.push_back(v);
    };
    for (std::uint32_t c = 0; c < hit->corner_count; ++c) visit(VH(int(hit->corners[c])), true);
    while (!stack.empty() && seen.size() < 4096) {
      const VH v = stack.back();
      stack.pop_back();
      for (VH w : m.vv_range(v)) visit(w, false);
    }
    std::sort(near.begin(), near.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    for (const auto& [d, v] : near)
      if (vertex_visible(mesh, index, camera, v)) return VertexPick{std::uint32_t(v.idx()), d};
    return std::nullopt;
  }
  // The ray misses the model (a touch beside its silhouette): project every
  // vertex. O(V).
  std::optional<VertexPick> best;
  for (VH v : m.vertices()) {
    const double dv = pixels(m.point(v));
    if (dv > max_pixels || (best && dv >= best->pixels) || is_pole(mesh, v)) continue;
    if (!vertex_visible(mesh, index, camera, v)) continue;
    best = VertexPick{std::uint32_t(v.idx()), dv};
  }
  return best;
}

LoopPick loop_at(const Mesh& mesh, std::uint32_t face, const OpenMesh::Vec3d& point) {
  const PolyMesh& m = mesh.poly();
  if (face >= m.n_faces())
    throw OutOfRangeError("face " + std::to_string(face) + " out of range (" +
                          std::to_string(m.n_faces()) + " faces)");
  const Structure& st = mesh.structure();
  LoopPick out;
  double dv = std::numeric_limits<double>::infinity(), de = dv;
  for (HH h : m.fh_range(FH(int(face)))) {
    const VH v = m.to_vertex_handle(h);
    const double d = (m.point(v) - point).sqrnorm();
    if (d < dv) dv = d, out.vertex = std::uint32_t(v.idx());
    if (mesh.kind(h) == EdgeKind::Rib) {
      const OpenMesh::Vec3d mid = 0.5 * (m.point(v) + m.point(m.from_vertex_handle(h)));
      const double d2 = (mid - point).sqrnorm();
      if (d2 < de) de = d2, out.rib_edge = std::uint32_t(m.edge_handle(h).idx());
    }
  }
  if (de == std::numeric_limits<double>::infinity())
    throw std::logic_error("face " + std::to_string(face) + " has no rib edge");
  out.rib_loop = std::uint32_t(st.edge_rib_loop[out.rib_edge]);
  out.node = st.skeleton.vertex_node[out.vertex];
  return out;
}

std::optional<VertexPick> pick_pole(const Mesh& mesh, const PickIndex& index, const Camera& camera,
                                    double x, double y, double max_pixels) {
  const ScreenDistances pixels(camera, x, y);
  std::optional<VertexPick> best;
  for (std::uint32_t p : mesh.structure().poles) {
    const double d = pixels(mesh.point(VH(int(p))));
    if (d > max_pixels || (best && d >= best->pixels)) continue;
    // A pole on the silhouette (a tube's end seen from the side) still
    // counts: its fan faces the eye only in part.
    if (!vertex_visible(mesh, index, camera, VH(int(p)), -0.5)) continue;
    best = VertexPick{p, d};
  }
  return best;
}

std::optional<std::uint32_t> nearest_vertex(const Mesh& mesh, const OpenMesh::Vec3d& p) {
  std::optional<std::uint32_t> best;
  double bd = std::numeric_limits<double>::infinity();
  for (VH v : mesh.poly().vertices()) {
    const double d = (mesh.point(v) - p).sqrnorm();
    if (d < bd && !is_pole(mesh, v)) bd = d, best = std::uint32_t(v.idx());
  }
  return best;
}

std::optional<std::uint32_t> nearest_pole(const Mesh& mesh, const OpenMesh::Vec3d& p) {
  std::optional<std::uint32_t> best;
  double bd = std::numeric_limits<double>::infinity();
  for (std::uint32_t q : mesh.structure().poles) {
    const double d = (mesh.point(VH(int(q))) - p).sqrnorm();
    if (d < bd) bd = d, best = q;
  }
  return best;
}

}  // namespace pam
