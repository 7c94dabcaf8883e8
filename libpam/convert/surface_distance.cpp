// libpam/convert — closest points and two-sided distance.
#include "convert/surface_distance.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>

namespace pam {

Eigen::Vector3d closest_point_on_triangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                          const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  if (!(ab.cross(ac).squaredNorm() > 1e-30 * ab.squaredNorm() * ac.squaredNorm())) {
    // Degenerate (collinear or point) triangle: the closest of its edges.
    auto on_segment = [&](const Eigen::Vector3d& x, const Eigen::Vector3d& y) {
      const Eigen::Vector3d d = y - x;
      const double dd = d.squaredNorm();
      return Eigen::Vector3d(dd > 0 ? x + std::clamp((p - x).dot(d) / dd, 0.0, 1.0) * d : x);
    };
    Eigen::Vector3d best = on_segment(a, b);
    for (const Eigen::Vector3d& q : {on_segment(b, c), on_segment(c, a)})
      if ((q - p).squaredNorm() < (best - p).squaredNorm()) best = q;
    return best;
  }
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + (d1 / (d1 - d3)) * ab;
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + (d2 / (d2 - d6)) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
  const double sum = va + vb + vc;
  const double denom = 1 / sum;
  return a + ab * (vb * denom) + ac * (vc * denom);
}

// A binary bounding-volume hierarchy over triangles in Morton (Z-curve)
// order of their centroids, halved at the middle of each range, boxes
// merged bottom-up, leaves of up to four triangles: O(m log m) for the sort
// and O(m) for the tree. Eigen's KdBVH was tried first: its minimiser keeps
// expanding queued volumes after the bound has dropped below them and
// allocates a queue per query, which made closest-point queries most of a
// conversion's time.
struct TriangleIndex::Impl {
  struct Node {
    Eigen::AlignedBox3d box;
    std::uint32_t first, count;  // leaf: triangles [first, first+count) of `order`; inner: count 0, children first, first+1
  };
  std::vector<Node> nodes;
  std::vector<std::uint32_t> order;
  std::vector<std::uint32_t> slot;      // inverse of `order`: position of each triangle
  std::vector<Eigen::Vector3d> corner;  // 3 per triangle, in `order`
  std::vector<std::uint64_t> code;      // Morton code of each triangle, in `order` (while building)

  void build(std::uint32_t node, std::uint32_t first, std::uint32_t count) {
    if (count <= 4) {
      Eigen::AlignedBox3d box;
      for (std::uint32_t i = 3 * first; i < 3 * (first + count); ++i) box.extend(corner[i]);
      nodes[node] = {box, first, count};
      return;
    }
    // Split where the highest differing bit of the Morton codes flips (the
    // LBVH rule), so each child covers one compact cell of the Z-curve; equal
    // codes split at the middle.
    std::uint32_t half = count / 2;
    const std::uint64_t a = code[first], b = code[first + count - 1];
    if (a != b) {
      const int bit = 63 - std::countl_zero(a ^ b);
      const std::uint64_t mask = ~((std::uint64_t(1) << bit) - 1);
      const std::uint64_t split = (b & mask);  // first code with that bit set
      half = std::uint32_t(std::lower_bound(code.begin() + first, code.begin() + first + count, split) - (code.begin() + first));
      if (half == 0 || half == count) half = count / 2;
    }
    const std::uint32_t left = std::uint32_t(nodes.size());
    nodes.emplace_back();
    nodes.emplace_back();
    build(left, first, half);
    build(left + 1, first + half, count - half);
    nodes[node] = {nodes[left].box.merged(nodes[left + 1].box), left, 0};
  }
};

namespace {
// The positions row by row: the column-major matrix reads three strided
// columns per corner, which made filling the corners half of an index's
// build on a 150k-triangle PAM.
std::vector<Eigen::Vector3d> position_rows(const TriangleMesh& mesh) {
  std::vector<Eigen::Vector3d> pos(static_cast<std::size_t>(mesh.positions.rows()));
  for (std::size_t v = 0; v < pos.size(); ++v) pos[v] = mesh.positions.row(Eigen::Index(v)).transpose();
  return pos;
}

// Spread the low 10 bits of x to every third bit.
std::uint64_t spread_bits(std::uint64_t x) {
  x &= 0x3ff;
  x = (x | (x << 16)) & 0x30000ff;
  x = (x | (x << 8)) & 0x300f00f;
  x = (x | (x << 4)) & 0x30c30c3;
  x = (x | (x << 2)) & 0x9249249;
  return x;
}
}  // namespace

TriangleIndex::TriangleIndex(const TriangleMesh& mesh) : impl_(std::make_unique<Impl>()) {
  Impl& I = *impl_;
  const std::uint32_t m = std::uint32_t(mesh.triangles.rows());
  if (m == 0) return;
  const std::vector<Eigen::Vector3d> pos = position_rows(mesh);
  const Eigen::Vector3d lo = mesh.positions.colwise().minCoeff().transpose(), hi = mesh.positions.colwise().maxCoeff().transpose();
  const Eigen::Vector3d scale = (1023.0 / (hi - lo).cwiseMax(1e-300).array()).matrix();
  // Morton codes (30 bits) sorted with the triangle index as the tie-break:
  // an LSD radix sort in three 10-bit passes over keys that start in
  // triangle order is stable, so it gives the (code, triangle) order of a
  // comparison sort in O(m).
  std::vector<std::uint64_t> key(m), other(m);
  for (std::uint32_t t = 0; t < m; ++t) {
    const Eigen::Vector3d c = (pos[std::size_t(mesh.triangles(t, 0))] + pos[std::size_t(mesh.triangles(t, 1))] +
                               pos[std::size_t(mesh.triangles(t, 2))]) / 3;
    const Eigen::Vector3d q = (c - lo).cwiseProduct(scale);
    const std::uint64_t code = spread_bits(std::uint64_t(q.x())) | (spread_bits(std::uint64_t(q.y())) << 1) |
                               (spread_bits(std::uint64_t(q.z())) << 2);
    key[t] = (code << 32) | t;
  }
  for (int shift = 32; shift < 62; shift += 10) {
    std::uint32_t count[1025] = {};
    for (const std::uint64_t k : key) ++count[((k >> shift) & 1023) + 1];
    for (int b = 0; b < 1024; ++b) count[b + 1] += count[b];
    for (const std::uint64_t k : key) other[count[(k >> shift) & 1023]++] = k;
    key.swap(other);
  }
  I.order.resize(m);
  I.code.resize(m);
  I.corner.resize(3 * std::size_t(m));
  for (std::uint32_t i = 0; i < m; ++i) {
    I.order[i] = std::uint32_t(key[i] & 0xffffffffu);
    I.code[i] = key[i] >> 32;
    for (int c = 0; c < 3; ++c) I.corner[3 * i + std::size_t(c)] = pos[std::size_t(mesh.triangles(I.order[i], c))];
  }
  I.slot.resize(m);
  for (std::uint32_t i = 0; i < m; ++i) I.slot[I.order[i]] = i;
  // A binary tree over leaves of at least one triangle has under 2m nodes:
  // reserving them keeps `build`'s references and the vector in place.
  I.nodes.reserve(2 * std::size_t(m));
  I.nodes.emplace_back();
  I.build(0, 0, m);
  I.code = {};
}
TriangleIndex::~TriangleIndex() = default;
TriangleIndex::TriangleIndex(TriangleIndex&&) noexcept = default;

Eigen::Vector3d TriangleIndex::closest(const Eigen::Vector3d& p, int* triangle, int hint) const {
  const Impl& I = *impl_;
  double best = std::numeric_limits<double>::infinity();
  Eigen::Vector3d best_point = p;
  int best_triangle = -1;
  if (I.order.empty()) {
    if (triangle) *triangle = -1;
    return p;
  }
  if (hint >= 0 && std::size_t(hint) < I.slot.size()) {
    const std::uint32_t i = I.slot[std::size_t(hint)];
    best_point = closest_point_on_triangle(p, I.corner[3 * i], I.corner[3 * i + 1], I.corner[3 * i + 2]);
    best = (best_point - p).squaredNorm();
    best_triangle = hint;
  }
  // Depth-first, nearer child first, pruned by the best distance so far.
  // Each entry keeps its box's distance, computed once when it was pushed.
  struct Entry {
    std::uint32_t node;
    double distance;
  };
  Entry stack[128];
  int top = 0;
  stack[top++] = {0, I.nodes[0].box.squaredExteriorDistance(p)};
  while (top > 0) {
    const Entry e = stack[--top];
    if (e.distance >= best) continue;
    const Impl::Node& n = I.nodes[e.node];
    if (n.count > 0) {
      for (std::uint32_t i = n.first; i < n.first + n.count; ++i) {
        const Eigen::Vector3d q = closest_point_on_triangle(p, I.corner[3 * i], I.corner[3 * i + 1], I.corner[3 * i + 2]);
        if (const double d = (q - p).squaredNorm(); d < best) best = d, best_point = q, best_triangle = int(I.order[i]);
      }
      continue;
    }
    const double da = I.nodes[n.first].box.squaredExteriorDistance(p), db = I.nodes[n.first + 1].box.squaredExteriorDistance(p);
    if (top + 2 > 128) continue;  // depth is about log2(m): never reached
    // Farther child below the nearer one; children beyond the bound are not pushed.
    const Entry near{da < db ? n.first : n.first + 1, std::min(da, db)}, far{da < db ? n.first + 1 : n.first, std::max(da, db)};
    if (far.distance < best) stack[top++] = far;
    if (near.distance < best) stack[top++] = near;
  }
  if (triangle) *triangle = best_triangle;
  return best_point;
}

bool TriangleIndex::within(const Eigen::Vector3d& p, double radius) const {
  const Impl& I = *impl_;
  if (I.order.empty() || !(radius >= 0)) return false;
  const double bound = radius * radius;
  // Depth-first, nearer child first; a box farther than the ball is never
  // entered, and the first triangle inside the ball ends the search.
  std::uint32_t stack[128];
  int top = 0;
  if (I.nodes[0].box.squaredExteriorDistance(p) > bound) return false;
  stack[top++] = 0;
  while (top > 0) {
    const Impl::Node& n = I.nodes[stack[--top]];
    if (n.count > 0) {
      for (std::uint32_t i = n.first; i < n.first + n.count; ++i)
        if ((closest_point_on_triangle(p, I.corner[3 * i], I.corner[3 * i + 1], I.corner[3 * i + 2]) - p)
                .squaredNorm() <= bound)
          return true;
      continue;
    }
    const double da = I.nodes[n.first].box.squaredExteriorDistance(p),
                 db = I.nodes[n.first + 1].box.squaredExteriorDistance(p);
    if (top + 2 > 128) continue;  // depth is about log2(m): never reached
    const std::uint32_t near = da < db ? n.first : n.first + 1, far = da < db ? n.first + 1 : n.first;
    if (std::max(da, db) <= bound) stack[top++] = far;
    if (std::min(da, db) <= bound) stack[top++] = near;
  }
  return false;
}

namespace {

// A uniform grid of cubic cells over a box, points bucketed by cell (CSR):
// O(n + cells) to build, the cells around a point in O(1). The cell is at
// least `cell` and grows until the grid has at most `budget` cells.
struct PointGrid {
  Eigen::Vector3d lo;
  double h = 1;
  Eigen::Vector3i dims;
  std::vector<std::uint32_t> first, items;
  PointGrid(const std::vector<Eigen::Vector3d>& pts, const std::vector<std::uint32_t>& ids, double cell,
            double budget) {
    Eigen::AlignedBox3d box;
    for (const std::uint32_t i : ids) box.extend(pts[i]);
    lo = box.min();
    const Eigen::Vector3d extent = box.sizes();
    h = std::max(cell, 1e-300);
    for (;;) {
      const Eigen::Vector3d n = (extent / h).array().floor() + 1;
      if (n.prod() <= budget) break;
      h *= 1.26;  // about 2x fewer cells per step
    }
    for (int k = 0; k < 3; ++k) dims[k] = int(std::floor(extent[k] / h)) + 1;
    first.assign(std::size_t(dims.prod()) + 1, 0);
    for (const std::uint32_t i : ids) ++first[cell_of(pts[i]) + 1];
    for (std::size_t c = 1; c < first.size(); ++c) first[c] += first[c - 1];
    items.resize(ids.size());
    std::vector<std::uint32_t> at(first.begin(), first.end() - 1);
    for (const std::uint32_t i : ids) items[at[cell_of(pts[i])]++] = i;
  }
  Eigen::Vector3i coords(const Eigen::Vector3d& p) const {
    Eigen::Vector3i c;
    for (int k = 0; k < 3; ++k) c[k] = std::clamp(int(std::floor((p[k] - lo[k]) / h)), 0, dims[k] - 1);
    return c;
  }
  std::size_t index(const Eigen::Vector3i& c) const {
    return (std::size_t(c[2]) * std::size_t(dims[1]) + std::size_t(c[1])) * std::size_t(dims[0]) + std::size_t(c[0]);
  }
  std::size_t cell_of(const Eigen::Vector3d& p) const { return index(coords(p)); }
  // Calls f(item) for the items of every cell meeting the box [a, b]; stops
  // and returns true when f does.
  template <class F>
  bool any_in_box(const Eigen::Vector3d& a, const Eigen::Vector3d& b, F&& f) const {
    const Eigen::Vector3i ca = coords(a), cb = coords(b);
    for (int z = ca[2]; z <= cb[2]; ++z)
      for (int y = ca[1]; y <= cb[1]; ++y)
        for (int x = ca[0]; x <= cb[0]; ++x) {
          const std::size_t c = index({x, y, z});
          for (std::uint32_t k = first[c]; k < first[c + 1]; ++k)
            if (f(items[k])) return true;
        }
    return false;
  }
};

}  // namespace

std::vector<bool> points_within(const TriangleMesh& surface, const std::vector<Eigen::Vector3d>& points,
                                double radius) {
  std::vector<bool> out(points.size(), false);
  const Eigen::Index m = surface.triangles.rows();
  if (!(radius > 0) || !std::isfinite(radius) || m == 0 || points.empty()) return out;
  // The surface's used vertices, bucketed by cells of the radius.
  const std::vector<Eigen::Vector3d> pos = position_rows(surface);
  std::vector<bool> used(pos.size(), false);
  for (Eigen::Index t = 0; t < m; ++t)
    for (int k = 0; k < 3; ++k) used[std::size_t(surface.triangles(t, k))] = true;
  std::vector<std::uint32_t> ids;
  for (std::size_t v = 0; v < pos.size(); ++v)
    if (used[v]) ids.push_back(std::uint32_t(v));
  const double r2 = radius * radius;
  const Eigen::Vector3d reach = Eigen::Vector3d::Constant(radius);
  {
    const PointGrid grid(pos, ids, radius, 4.0 * double(ids.size()) + 64);
    for (std::size_t i = 0; i < points.size(); ++i)
      out[i] = grid.any_in_box(points[i] - reach, points[i] + reach,
                               [&](std::uint32_t v) { return (pos[v] - points[i]).squaredNorm() <= r2; });
  }
  // The points left over, and the triangles whose box, grown by the radius,
  // holds one of them: no other triangle can be within the radius.
  std::vector<std::uint32_t> left;
  for (std::size_t i = 0; i < points.size(); ++i)
    if (!out[i]) left.push_back(std::uint32_t(i));
  if (left.empty()) return out;
  // Cells of about the radius even for a few points (up to one per
  // triangle): with coarse cells every triangle near a cluster of them
  // would test the whole cluster.
  const PointGrid far(points, left, radius, 4.0 * double(left.size()) + double(m) + 64);
  // Cells within two of a leftover point's: a triangle no wider than a cell
  // (the cell is at least the radius) reaches only points within two cells
  // of its first corner's, so most triangles are dismissed by one lookup.
  std::vector<bool> hot(far.first.size() - 1, false);
  for (const std::uint32_t i : left) {
    const Eigen::Vector3i c = far.coords(points[i]);
    for (int z = std::max(c[2] - 2, 0); z <= std::min(c[2] + 2, far.dims[2] - 1); ++z)
      for (int y = std::max(c[1] - 2, 0); y <= std::min(c[1] + 2, far.dims[1] - 1); ++y)
        for (int x = std::max(c[0] - 2, 0); x <= std::min(c[0] + 2, far.dims[0] - 1); ++x) hot[far.index({x, y, z})] = true;
  }
  TriangleMesh near;
  near.positions = surface.positions;
  std::vector<Eigen::Index> keep;
  for (Eigen::Index t = 0; t < m; ++t) {
    Eigen::AlignedBox3d box;
    for (int k = 0; k < 3; ++k) box.extend(pos[std::size_t(surface.triangles(t, k))]);
    if ((box.sizes().array() <= far.h).all() && !hot[far.cell_of(box.min())]) continue;
    const Eigen::Vector3d a = box.min() - reach, b = box.max() + reach;
    if (far.any_in_box(a, b, [&](std::uint32_t i) {
          return (points[i].array() >= a.array()).all() && (points[i].array() <= b.array()).all();
        }))
      keep.push_back(t);
  }
  if (keep.empty()) return out;
  near.triangles.resize(Eigen::Index(keep.size()), 3);
  for (std::size_t i = 0; i < keep.size(); ++i) near.triangles.row(Eigen::Index(i)) = surface.triangles.row(keep[i]);
  const TriangleIndex index(near);
  for (const std::uint32_t i : left) out[i] = index.within(points[i], radius);
  return out;
}

SurfaceDistance two_sided_distance(const TriangleMesh& a, const TriangleMesh& b, ProgressTicker* ticker) {
  ProgressTicker none;
  ProgressTicker& progress = ticker ? *ticker : none;
  double max = 0, sum = 0;
  std::size_t count = 0;
  auto one_side = [&](const TriangleMesh& from, const TriangleMesh& to) {
    const TriangleIndex index(to);
    progress.poll();
    auto measure = [&](const Eigen::Vector3d& p) {
      const double d = (index.closest(p) - p).norm();
      max = std::max(max, d);
      sum += d * d;
      ++count;
    };
    for (Eigen::Index v = 0; v < from.positions.rows(); ++v) {
      if ((v & 255) == 0) progress.poll();
      measure(from.positions.row(v).transpose());
    }
    for (Eigen::Index t = 0; t < from.triangles.rows(); ++t) {
      if ((t & 255) == 0) progress.poll();
      Eigen::Vector3d c = Eigen::Vector3d::Zero();
      for (int k = 0; k < 3; ++k) c += from.positions.row(from.triangles(t, k)).transpose();
      measure(c / 3);
    }
  };
  one_side(a, b);
  one_side(b, a);
  return {max, count ? std::sqrt(sum / double(count)) : 0.0};
}

}  // namespace pam
