// libpam/sculpt — the picking BVH. Median splits on the longest axis of the
// face centroids' box (O(F log F)); a refit recomputes boxes bottom-up
// (children always follow their parent in the node array).
#include "sculpt/pick_index.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pam {
namespace {

using Vec = OpenMesh::Vec3d;
constexpr std::uint32_t kLeafSize = 4;

// Ray-box slab test; returns the entry distance or +inf.
double hit_box(const Vec& lo, const Vec& hi, const Vec& o, const Vec& inv, double t_max) {
  double t0 = 0, t1 = t_max;
  for (int a = 0; a < 3; ++a) {
    double n = (lo[a] - o[a]) * inv[a], f = (hi[a] - o[a]) * inv[a];
    if (n > f) std::swap(n, f);
    t0 = n > t0 ? n : t0;
    t1 = f < t1 ? f : t1;
    if (t0 > t1) return std::numeric_limits<double>::infinity();
  }
  return t0;
}

// Möller-Trumbore; returns t (or +inf) and the barycentric u, v of b and c.
double hit_triangle(const Vec& o, const Vec& d, const Vec& a, const Vec& b, const Vec& c, double& u,
                    double& v) {
  const Vec e1 = b - a, e2 = c - a, p = OpenMesh::cross(d, e2);
  const double det = OpenMesh::dot(e1, p);
  if (std::abs(det) < 1e-300) return std::numeric_limits<double>::infinity();
  const double inv = 1 / det;
  const Vec s = o - a;
  u = OpenMesh::dot(s, p) * inv;
  if (u < 0 || u > 1) return std::numeric_limits<double>::infinity();
  const Vec q = OpenMesh::cross(s, e1);
  v = OpenMesh::dot(d, q) * inv;
  if (v < 0 || u + v > 1) return std::numeric_limits<double>::infinity();
  const double t = OpenMesh::dot(e2, q) * inv;
  return t > 0 ? t : std::numeric_limits<double>::infinity();
}

}  // namespace

void PickIndex::sync(const Mesh& mesh) {
  if (mesh_ != &mesh || topology_revision_ != mesh.topology_revision()) build(mesh);
  else if (revision_ != mesh.revision()) refit(mesh);
  mesh_ = &mesh;
  revision_ = mesh.revision();
  topology_revision_ = mesh.topology_revision();
}

void PickIndex::build(const Mesh& mesh) {
  ++rebuilds_;
  const PolyMesh& m = mesh.poly();
  const std::size_t nf = m.n_faces();
  corner_start_.assign(nf + 1, 0);
  corners_.clear();
  corners_.reserve(4 * nf);
  for (FH f : m.faces()) {
    corner_start_[std::size_t(f.idx())] = std::uint32_t(corners_.size());
    for (VH v : m.fv_range(f)) corners_.push_back(std::uint32_t(v.idx()));
  }
  corner_start_[nf] = std::uint32_t(corners_.size());
  order_.resize(nf);
  for (std::size_t i = 0; i < nf; ++i) order_[i] = std::uint32_t(i);
  std::vector<Vec> centre(nf);
  const Vec* p = m.points();
  for (std::size_t f = 0; f < nf; ++f) {
    Vec c(0, 0, 0);
    for (std::uint32_t k = corner_start_[f]; k < corner_start_[f + 1]; ++k) c += p[corners_[k]];
    centre[f] = c / double(corner_start_[f + 1] - corner_start_[f]);
  }
  nodes_.clear();
  nodes_.reserve(nf ? 2 * (nf / kLeafSize + 1) : 1);
  nodes_.push_back(Node{Vec(0, 0, 0), Vec(0, 0, 0), 0, std::uint32_t(nf), 0});
  // Split breadth-first from an explicit stack of node ids.
  std::vector<std::uint32_t> stack{0};
  while (!stack.empty()) {
    const std::uint32_t id = stack.back();
    stack.pop_back();
    const std::uint32_t first = nodes_[id].first, count = nodes_[id].count;
    if (count <= kLeafSize) continue;
    Vec lo(std::numeric_limits<double>::infinity()), hi(-std::numeric_limits<double>::infinity());
    for (std::uint32_t i = first; i < first + count; ++i) {
      lo.minimize(centre[order_[i]]);
      hi.maximize(centre[order_[i]]);
    }
    const Vec ext = hi - lo;
    const int axis = ext[0] >= ext[1] && ext[0] >= ext[2] ? 0 : (ext[1] >= ext[2] ? 1 : 2);
    const std::uint32_t half = count / 2;
    std::nth_element(order_.begin() + first, order_.begin() + first + half, order_.begin() + first + count,
                     [&](std::uint32_t a, std::uint32_t b) { return centre[a][axis] < centre[b][axis]; });
    const std::uint32_t left = std::uint32_t(nodes_.size());
    nodes_.push_back(Node{Vec(0, 0, 0), Vec(0, 0, 0), first, half, 0});
    nodes_.push_back(Node{Vec(0, 0, 0), Vec(0, 0, 0), first + half, count - half, 0});
    nodes_[id].left = left;
    nodes_[id].count = 0;
    stack.push_back(left);
    stack.push_back(left + 1);
  }
  refit(mesh);
  --refits_;
}

void PickIndex::refit(const Mesh& mesh) {
  ++refits_;
  const Vec* p = mesh.poly().points();
  for (std::size_t i = nodes_.size(); i-- > 0;) {
    Node& n = nodes_[i];
    Vec lo(std::numeric_limits<double>::infinity()), hi(-std::numeric_limits<double>::infinity());
    if (n.count > 0 || n.left == 0) {
      for (std::uint32_t j = n.first; j < n.first + n.count; ++j) {
        const std::uint32_t f = order_[j];
        for (std::uint32_t k = corner_start_[f]; k < corner_start_[f + 1]; ++k) {
          lo.minimize(p[corners_[k]]);
          hi.maximize(p[corners_[k]]);
        }
      }
    } else {
      const Node &a = nodes_[n.left], &b = nodes_[n.left + 1];
      lo = a.lo;
      lo.minimize(b.lo);
      hi = a.hi;
      hi.maximize(b.hi);
    }
    n.lo = lo;
    n.hi = hi;
  }
}

template <class Visit>
void PickIndex::traverse(const Ray& ray, double t_max, Visit&& visit) const {
  if (nodes_.empty() || order_.empty()) return;
  const Vec inv(1 / ray.direction[0], 1 / ray.direction[1], 1 / ray.direction[2]);
  std::uint32_t stack[128];
  int top = 0;
  stack[top++] = 0;
  double best = t_max;
  while (top > 0) {
    const Node& n = nodes_[stack[--top]];
    if (hit_box(n.lo, n.hi, ray.origin, inv, best) == std::numeric_limits<double>::infinity()) continue;
    if (n.count > 0 || n.left == 0) {
      for (std::uint32_t j = n.first; j < n.first + n.count; ++j)
        if (visit(order_[j], best)) return;
    } else if (top + 2 <= 128) {
      const Node &a = nodes_[n.left], &b = nodes_[n.left + 1];
      const double ta = hit_box(a.lo, a.hi, ray.origin, inv, best);
      const double tb = hit_box(b.lo, b.hi, ray.origin, inv, best);
      // Nearer child last, so it is visited first.
      if (ta < tb) {
        stack[top++] = n.left + 1;
        stack[top++] = n.left;
      } else {
        stack[top++] = n.left;
        stack[top++] = n.left + 1;
      }
    }
  }
}

std::optional<RayHit> PickIndex::cast(const Mesh& mesh, const Ray& ray) const {
  const Vec* p = mesh.poly().points();
  std::optional<RayHit> out;
  traverse(ray, std::numeric_limits<double>::infinity(), [&](std::uint32_t f, double& best) {
    const std::uint32_t s = corner_start_[f], n = corner_start_[f + 1] - s;
    for (std::uint32_t k = 1; k + 1 < n; ++k) {
      double u, v;
      const double t = hit_triangle(ray.origin, ray.direction, p[corners_[s]], p[corners_[s + k]],
                                    p[corners_[s + k + 1]], u, v);
      if (t < best) {
        best = t;
        RayHit h;
        h.face = f;
        h.t = t;
        h.point = ray.origin + t * ray.direction;
        h.corner_count = std::min<std::uint32_t>(n, 4);
        for (std::uint32_t c = 0; c < h.corner_count; ++c) h.corners[c] = corners_[s + c];
        h.weights = {0, 0, 0, 0};
        h.weights[0] = 1 - u - v;
        if (k < 4) h.weights[k] += u;
        if (k + 1 < 4) h.weights[k + 1] += v;
        out = h;
      }
    }
    return false;
  });
  return out;
}

bool PickIndex::occluded(const Mesh& mesh, const Vec& from, const Vec& to) const {
  const Vec d = to - from;
  const double len = d.norm();
  if (!(len > 0)) return false;
  const Ray ray{from, d / len};
  const double gap = 1e-6 * len + 1e-9;
  bool hit = false;
  const Vec* p = mesh.poly().points();
  traverse(ray, len - gap, [&](std::uint32_t f, double& best) {
    const std::uint32_t s = corner_start_[f], n = corner_start_[f + 1] - s;
    for (std::uint32_t k = 1; k + 1 < n; ++k) {
      double u, v;
      const double t = hit_triangle(ray.origin, ray.direction, p[corners_[s]], p[corners_[s + k]],
                                    p[corners_[s + k + 1]], u, v);
      if (t > gap && t < best) {
        hit = true;
        return true;
      }
    }
    return false;
  });
  return hit;
}

}  // namespace pam
