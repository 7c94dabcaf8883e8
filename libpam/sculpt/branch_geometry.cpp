// libpam/sculpt — curves and tubes for the branch tools (§6).
#include "sculpt/branch_geometry.h"

#include "ops/incise.h"
#include "ops/stitch.h"
#include "sculpt/sweep_tube.h"

#include <Eigen/Geometry>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace pam {
namespace {

using Vec = OpenMesh::Vec3d;

Vec rotate(const Vec& v, const Vec& axis, double angle) {
  const Eigen::Vector3d r = Eigen::AngleAxisd(angle, Eigen::Vector3d(axis[0], axis[1], axis[2])) *
                            Eigen::Vector3d(v[0], v[1], v[2]);
  return Vec(r[0], r[1], r[2]);
}

}  // namespace

std::vector<Vec> aligned_curve(std::span<const Vec> curve, const Vec& origin, const Vec& direction, double falloff) {
  std::vector<Vec> p;
  for (const Vec& c : curve)
    if (p.empty() || (c - p.back()).norm() > 0) p.push_back(c);
  const double length = polyline_length(p);
  if (p.size() < 2 || !(length > 0)) throw std::invalid_argument("the branch's curve has zero length");
  // Start tangent over the first 5 % of the arc (robust to touch jitter).
  Vec t0(0, 0, 0);
  for (std::size_t i = 1; i < p.size(); ++i) {
    t0 = p[i] - p[0];
    if (t0.norm() >= 0.05 * length) break;
  }
  t0.normalize();
  Vec axis(0, 0, 0);
  double angle = 0;
  if (direction.norm() > 0 && falloff > 0) {
    const Vec n = direction / direction.norm();
    axis = OpenMesh::cross(t0, n);
    angle = std::atan2(axis.norm(), OpenMesh::dot(t0, n));
    if (axis.norm() < 1e-12) {
      axis = OpenMesh::cross(t0, std::abs(t0[0]) < 0.9 ? Vec(1, 0, 0) : Vec(0, 1, 0));
      angle = OpenMesh::dot(t0, n) < 0 ? M_PI : 0.0;
    }
    axis.normalize();
  }
  std::vector<Vec> out{origin};
  double s = 0;
  for (std::size_t i = 1; i < p.size(); ++i) {
    const Vec d = p[i] - p[i - 1];
    const double l = d.norm();
    double a = 0;
    if (angle != 0) {
      const double x = std::clamp((s + 0.5 * l) / (falloff * length), 0.0, 1.0);
      a = 1 - x * x * (3 - 2 * x);
    }
    out.push_back(out.back() + (a != 0 ? rotate(d, axis, a * angle) : d));
    s += l;
  }
  return out;
}

std::vector<VH> rib_path_around(const Mesh& mesh, const std::vector<HH>& walk, double width, std::size_t count) {
  const PolyMesh& m = mesh.poly();
  const std::size_t n = walk.size();
  auto len = [&](HH h) { return (m.point(m.to_vertex_handle(h)) - m.point(m.from_vertex_handle(h))).norm(); };
  std::size_t fwd = 0, back = 0;
  double lf = 0, lb = 0;
  auto more = [&] {
    if (fwd + back + 2 >= n) return false;
    if (count > 0) return fwd + back < count;
    return lf + lb < width || fwd + back < 2;
  };
  while (more()) {
    if (lf <= lb) lf += len(walk[fwd++]);
    else lb += len(walk[n - 1 - back++]);
  }
  std::vector<VH> path;
  for (std::size_t j = back; j > 0; --j) path.push_back(m.from_vertex_handle(walk[n - j]));
  path.push_back(m.from_vertex_handle(walk[0]));
  for (std::size_t i = 0; i < fwd; ++i) path.push_back(m.to_vertex_handle(walk[i]));
  return path;
}

std::vector<std::uint32_t> open_incision(Mesh& mesh, Journal& journal, HH boundary, const std::vector<VH>& path) {
  PolyMesh& m = mesh.poly();
  const std::size_t n = path.size() - 1;
  double path_len = 0;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) path_len += (m.point(path[i + 1]) - m.point(path[i])).norm();
  const std::vector<HH> hole = boundary_loop(m, boundary);
  std::size_t start = 0;
  while (start < hole.size() && m.from_vertex_handle(hole[start]) != path.front()) ++start;
  if (start == hole.size()) throw std::logic_error("open_incision: the hole misses its path");
  std::vector<std::uint32_t> ids;
  std::vector<Vec> target;
  for (std::size_t k = 1; k < 2 * n; ++k) {
    if (k == n) continue;
    const VH p = m.from_vertex_handle(hole[(start + k) % hole.size()]);
    VH q;
    for (HH o : m.voh_range(p))
      if (mesh.kind(o) == EdgeKind::Spine) q = m.to_vertex_handle(o);
    if (!q.is_valid()) throw std::logic_error("open_incision: an opening vertex has no spine");
    const Vec d = m.point(q) - m.point(p);
    const double dl = d.norm();
    if (!(dl > 0)) continue;
    const double h = std::min(0.5 * path_len, 0.45 * dl) * std::abs(std::sin(M_PI * double(k) / double(n)));
    ids.push_back(std::uint32_t(p.idx()));
    target.push_back(m.point(p) + (h / dl) * d);
  }
  journal.record_move(mesh, "open incision", ids);
  for (std::size_t i = 0; i < ids.size(); ++i) mesh.set_point(VH(int(ids[i])), target[i]);
  return ids;
}

int best_stitch_rotation(const Mesh& mesh, HH first, HH second) {
  const PolyMesh& m = mesh.poly();
  const std::vector<HH> a = boundary_loop(m, first), b = boundary_loop(m, second);
  const int n = int(a.size());
  int best = 0;
  double best_cost = std::numeric_limits<double>::infinity();
  for (int r = 0; r < n; ++r) {
    double cost = 0;
    for (int i = 0; i < n && cost < best_cost; ++i)
      cost += (m.point(m.from_vertex_handle(a[i])) - m.point(m.from_vertex_handle(b[((r - i) % n + n) % n]))).sqrnorm();
    if (cost < best_cost) best_cost = cost, best = r;
  }
  return best;
}

GrownTube grow_tube(Mesh& mesh, Journal& scratch, HH hole, const std::vector<Vec>& skeleton, double radius,
                    const BranchOptions& o) {
  PolyMesh& m = mesh.poly();
  const std::vector<HH> loop = boundary_loop(m, hole);
  const std::size_t k = loop.size();
  std::vector<Vec> base;
  for (HH h : loop) base.push_back(m.point(m.from_vertex_handle(h)));
  const Vec c0 = skeleton.front();
  // Tangent at the base from the first stretch of the curve.
  const double length = polyline_length(skeleton);
  Vec t0 = skeleton[1] - skeleton[0];
  for (std::size_t i = 1; i < skeleton.size() && t0.norm() < 0.05 * length; ++i) t0 = skeleton[i] - skeleton[0];
  t0.normalize();
  // Loops run counter-clockwise about the curve (sweep_tube's convention).
  double turn = 0;
  for (std::size_t i = 0; i < k; ++i) turn += OpenMesh::dot(OpenMesh::cross(base[i] - c0, base[(i + 1) % k] - c0), t0);
  if (turn < 0) std::reverse(base.begin() + 1, base.end());
  const double spacing = o.loop_spacing > 0 ? o.loop_spacing : 2 * M_PI * radius / double(k);
  if (!(spacing > 0) || !std::isfinite(spacing)) throw std::invalid_argument("the branch's loop spacing is not positive");
  std::vector<Vec> centre = resample_polyline(skeleton, {}, std::min(spacing, 0.5 * length));
  if (centre.size() < 3) centre = {skeleton.front(), 0.5 * (skeleton.front() + skeleton.back()), skeleton.back()};
  const std::size_t M = centre.size() - 1;  // loops at 1..M-1, pole at M
  std::vector<double> s(centre.size(), 0), r(M - 1, radius);
  for (std::size_t i = 1; i < centre.size(); ++i) s[i] = s[i - 1] + (centre[i] - centre[i - 1]).norm();
  const double L = s.back();
  for (std::size_t i = 1; i < M; ++i)
    if (o.round_tip && s[i] > L - radius) {
      const double x = (s[i] - (L - radius)) / radius;
      r[i - 1] = radius * std::sqrt(std::max(0.09, 1 - x * x));
    }
  Vec u0 = base[0] - c0;
  u0 -= OpenMesh::dot(u0, t0) * t0;
  TubeLoops tube = sweep_circles(std::span<const Vec>(centre).subspan(1, M - 1), r, std::uint32_t(k), u0);
  // The first new loop is halfway between the opening's shape and a circle.
  for (std::size_t j = 0; j < k && !tube.loops.empty(); ++j)
    tube.loops[0][j] = 0.5 * (base[j] + (centre[1] - c0)) + 0.5 * tube.loops[0][j];
  tube.loops.insert(tube.loops.begin(), base);
  tube.end_pole = centre.back();
  const std::uint32_t first = append_tube(mesh, &scratch, tube);
  std::uint32_t pole = first + std::uint32_t(tube.loops.size() * k);
  const HH open_end = tube_boundary(mesh, first, std::uint32_t(k), 0);
  if (!open_end.is_valid()) throw std::logic_error("grow_tube: the tube has no open end");
  const Renumbering ren = stitch_boundaries(mesh, &scratch, hole, open_end, best_stitch_rotation(mesh, hole, open_end));
  for (auto [from, to] : ren.vertices)
    if (std::uint32_t(from) == pole) pole = std::uint32_t(to);
  return GrownTube{pole};
}

}  // namespace pam
