// libpam/sculpt — contouring gesture (§6 "Sculpting and Smoothing").
#include "sculpt/contour_gesture.h"

#include "mesh/errors.h"
#include "sculpt/pick.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <stdexcept>
#include <string>
#include <utility>

namespace pam {
namespace {

using Vec = OpenMesh::Vec3d;

double smoothstep(double x) {
  x = std::clamp(x, 0.0, 1.0);
  return x * x * (3 - 2 * x);
}

bool finite(const Vec& v) { return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]); }

// The unit part of `d` in the plane with unit normal `n`, or zero when `d`
// is (nearly) along the normal.
Vec in_plane(const Vec& d, const Vec& n) {
  const Vec p = d - OpenMesh::dot(d, n) * n;
  const double len = p.norm();
  return len > 1e-9 * d.norm() && len > 0 ? p / len : Vec(0, 0, 0);
}

}  // namespace

bool ContourGesture::collect(const Mesh& mesh, std::uint32_t start, const Vec& side, const Vec& axis,
                             bool anisotropic, double& reach, std::uint32_t gen, std::uint32_t avoid,
                             Collected& out) {
  const Skeleton& sk = mesh.structure().skeleton;
  const PolyMesh& m = mesh.poly();
  const EdgeKind* kinds = mesh.kinds();
  if (node_slot_.size() < sk.node_count()) node_slot_.resize(sk.node_count(), 0);
  const std::uint32_t vgen = vertex_mark_.next(mesh.n_vertices());
  const std::uint32_t ngen = node_mark_.next(sk.node_count());
  // Discovered nodes: their vertices (gathered along the node's rib edges:
  // a node is a connected set of rib edges, §3), barycentre and skeletal
  // distance from the centre loop.
  struct Node {
    std::uint32_t id = 0, first = 0, count = 0;
    Vec bary{0, 0, 0};
    double distance = std::numeric_limits<double>::infinity();
    bool settled = false;
  };
  std::vector<Node> nodes;
  std::vector<std::uint32_t> verts;
  auto for_out = [&](std::uint32_t v, auto&& visit) {
    const HH h0 = m.halfedge_handle(VH(int(v)));
    if (!h0.is_valid()) return;
    HH h = h0;
    do {
      visit(h);
      h = m.next_halfedge_handle(m.opposite_halfedge_handle(h));
    } while (h != h0);
  };
  auto discover = [&](std::uint32_t node, std::uint32_t seed) {
    node_mark_[node] = ngen;
    node_slot_[node] = std::uint32_t(nodes.size());
    Node nd;
    nd.id = node;
    nd.first = std::uint32_t(verts.size());
    vertex_mark_[seed] = vgen;
    verts.push_back(seed);
    for (std::size_t i = nd.first; i < verts.size(); ++i)
      for_out(verts[i], [&](HH h) {
        if (kinds[h.idx() >> 1] != EdgeKind::Rib) return;
        const std::uint32_t w = std::uint32_t(m.to_vertex_handle(h).idx());
        if (vertex_mark_[w] == vgen || sk.vertex_node[w] != node) return;
        vertex_mark_[w] = vgen;
        verts.push_back(w);
      });
    nd.count = std::uint32_t(verts.size()) - nd.first;
    for (std::uint32_t k = nd.first; k < nd.first + nd.count; ++k) nd.bary += m.point(VH(int(verts[k])));
    nd.bary /= double(nd.count);
    nodes.push_back(nd);
  };
  const std::uint32_t n0 = sk.vertex_node[start];
  discover(n0, start);
  nodes[0].distance = 0;
  if (reach == 0) {
    double r = 0;
    for (std::uint32_t k = 0; k < nodes[0].count; ++k) r += (m.point(VH(int(verts[k]))) - nodes[0].bary).norm();
    reach = 1.5 * r / double(nodes[0].count);
    if (!(reach > 0)) reach = std::numeric_limits<double>::min();
  }
  // Dijkstra over the skeleton nodes met through spine edges, stopping at
  // the reach: only the loops within reach (and their neighbours) are
  // gathered.
  using Entry = std::pair<double, std::uint32_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
  queue.push({0.0, 0u});
  std::vector<std::uint32_t> within;  // slots, nearest first
  while (!queue.empty()) {
    const auto [d, slot] = queue.top();
    queue.pop();
    if (nodes[slot].settled || d > nodes[slot].distance) continue;
    if (d >= reach) break;
    nodes[slot].settled = true;
    const std::uint32_t id = nodes[slot].id;
    if (node_included_[id] == avoid && avoid != gen) return false;
    node_included_[id] = gen;
    within.push_back(slot);
    if (sk.node_kind[id] == NodeKind::Pole) continue;
    const std::uint32_t first = nodes[slot].first, count = nodes[slot].count;
    for (std::uint32_t k = first; k < first + count; ++k)
      for_out(verts[k], [&](HH h) {
        if (kinds[h.idx() >> 1] == EdgeKind::Rib) return;
        const std::uint32_t w = std::uint32_t(m.to_vertex_handle(h).idx());
        const std::uint32_t node = sk.vertex_node[w];
        if (node == id) return;
        if (node_mark_[node] != ngen) discover(node, w);
        Node& nb = nodes[node_slot_[node]];
        const double nd = d + (nb.bary - nodes[slot].bary).norm();
        if (!nb.settled && nd < nb.distance) nb.distance = nd, queue.push({nd, node_slot_[node]});
      });
  }
  // Each loop within reach: its scaling directions and weights.
  const bool one_side = side.sqrnorm() > 0;
  const Vec side_unit = one_side ? side / side.norm() : Vec(0, 0, 0);
  const Vec axis_unit = anisotropic ? axis / axis.norm() : Vec(0, 0, 0);
  for (std::uint32_t slot : within) {
    const Node& nd = nodes[slot];
    const double w_loop = 1 - smoothstep(nd.distance / reach);
    out.nodes.push_back(nd.id);
    out.distance.push_back(nd.distance);
    out.node_weight.push_back(w_loop);
    if (sk.node_kind[nd.id] == NodeKind::Pole || !(w_loop > 0)) continue;  // a pole is its own barycentre
    Vec normal(0, 0, 0), s(0, 0, 0), a(0, 0, 0);
    if (one_side || anisotropic) {
      Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
      for (std::uint32_t k = nd.first; k < nd.first + nd.count; ++k) {
        const Vec o = m.point(VH(int(verts[k]))) - nd.bary;
        const Eigen::Vector3d e(o[0], o[1], o[2]);
        cov += e * e.transpose();
      }
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es;
      es.computeDirect(cov);
      const Eigen::Vector3d n = es.eigenvectors().col(0);
      normal = Vec(n[0], n[1], n[2]);
      if (one_side && (s = in_plane(side_unit, normal)).sqrnorm() == 0) continue;  // side along the skeleton
      if (anisotropic && (a = in_plane(axis_unit, normal)).sqrnorm() == 0) continue;
    }
    for (std::uint32_t k = nd.first; k < nd.first + nd.count; ++k) {
      const std::uint32_t v = verts[k];
      const Vec p = m.point(VH(int(v)));
      const Vec o = p - nd.bary;
      double w = w_loop;
      if (one_side) {
        const Vec planar = o - OpenMesh::dot(o, normal) * normal;
        const double len = planar.norm();
        const double cosine = len > 0 ? OpenMesh::dot(planar, s) / len : 0;
        if (!(cosine > 0)) continue;  // the other side stays bit-identical
        w *= smoothstep(cosine);
      }
      if (!(w > 0)) continue;
      out.ids.push_back(v);
      out.pos.push_back(p);
      out.dir.push_back(anisotropic ? OpenMesh::dot(o, a) * a : o);
      out.weight.push_back(w);
    }
  }
  return true;
}

void ContourGesture::begin(Mesh& mesh, std::uint32_t loop_vertex, const Vec& side, const Vec& axis,
                           const ContourOptions& options) {
  if (active()) throw std::logic_error("a contour gesture is already active; end or cancel it first");
  if (loop_vertex >= mesh.n_vertices())
    throw OutOfRangeError("contour vertex " + std::to_string(loop_vertex) + " is out of range (" +
                          std::to_string(mesh.n_vertices()) + " vertices)");
  if (!finite(side)) throw NonFiniteError("the contour side direction is not finite");
  if (!finite(axis)) throw NonFiniteError("the contour axis is not finite");
  if (options.anisotropic && !(axis.sqrnorm() > 0))
    throw std::invalid_argument("anisotropic contouring needs a non-zero axis");
  if (!(std::isfinite(options.reach) && options.reach >= 0))
    throw std::invalid_argument("contour reach must be finite and not negative, got " + std::to_string(options.reach));
  const std::optional<MirrorPlane> plane =
      options.mirror ? std::optional<MirrorPlane>(checked_plane(*options.mirror)) : std::nullopt;
  const Skeleton& sk = mesh.structure().skeleton;
  if (sk.node_kind[sk.vertex_node[loop_vertex]] == NodeKind::Pole)
    throw std::invalid_argument("contour vertex " + std::to_string(loop_vertex) +
                                " is a pole; touch a rib loop");
  double reach = options.reach;
  // Nothing throws from here on: reuse the last gesture's arrays.
  Collected c;
  capture_.recycle(c.ids, c.pos);
  c.dir.swap(direction_), c.weight.swap(weight_);
  c.dir.clear(), c.weight.clear();
  const std::uint32_t g1 = node_included_.next(sk.node_count());
  collect(mesh, loop_vertex, side, axis, options.anisotropic, reach, g1, g1, c);
  bool mirrored = false;
  if (plane) {
    if (const auto twin = nearest_vertex(mesh, reflect_point(*plane, mesh.point(VH(int(loop_vertex)))))) {
      Collected t;
      const std::uint32_t g2 = node_included_.next(sk.node_count());
      if (collect(mesh, *twin, reflect_vector(*plane, side), reflect_vector(*plane, axis), options.anisotropic,
                  reach, g2, g1, t)) {
        mirrored = true;
        c.ids.insert(c.ids.end(), t.ids.begin(), t.ids.end());
        c.pos.insert(c.pos.end(), t.pos.begin(), t.pos.end());
        c.dir.insert(c.dir.end(), t.dir.begin(), t.dir.end());
        c.weight.insert(c.weight.end(), t.weight.begin(), t.weight.end());
        c.nodes.insert(c.nodes.end(), t.nodes.begin(), t.nodes.end());
        c.distance.insert(c.distance.end(), t.distance.begin(), t.distance.end());
        c.node_weight.insert(c.node_weight.end(), t.node_weight.begin(), t.node_weight.end());
      }
    }
  }
  direction_ = std::move(c.dir);
  weight_ = std::move(c.weight);
  loop_node_ = std::move(c.nodes);
  loop_distance_ = std::move(c.distance);
  loop_weight_ = std::move(c.node_weight);
  reach_ = reach;
  mirrored_ = mirrored;
  capture_.start(mesh, std::move(c.ids), std::move(c.pos));
}

void ContourGesture::update(double scale) {
  Mesh& mesh = capture_.live("ContourGesture::update");
  if (!std::isfinite(scale)) throw NonFiniteError("contour scale is not finite");
  if (!(scale > 0)) throw std::invalid_argument("contour scale must be positive, got " + std::to_string(scale));
  PolyMesh& m = mesh.poly();
  const std::vector<std::uint32_t>& ids = capture_.ids();
  const std::vector<Vec>& pos = capture_.begin_pos();
  const double s = scale - 1;
  for (std::size_t k = 0; k < ids.size(); ++k) m.point(VH(int(ids[k]))) = pos[k] + (s * weight_[k]) * direction_[k];
  capture_.wrote();
}

}  // namespace pam
