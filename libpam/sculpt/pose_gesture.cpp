// libpam/sculpt — branch posing gesture (§6 "Branch deformation").
#include "sculpt/pose_gesture.h"

#include "mesh/errors.h"
#include "sculpt/gesture_capture.h"
#include "sculpt/pick.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace pam {
namespace {

using Vec = OpenMesh::Vec3d;

// The skeleton's node adjacency as compressed rows (self-loops dropped,
// repeated arcs kept). O(nodes + arcs).
struct Adjacency {
  std::vector<std::uint32_t> start, to;
  std::span<const std::uint32_t> of(std::uint32_t n) const {
    return {to.data() + start[n], to.data() + start[n + 1]};
  }
};

Adjacency adjacency(const Skeleton& sk) {
  Adjacency a;
  a.start.assign(sk.node_count() + 1, 0);
  for (auto [x, y] : sk.arcs)
    if (x != y) ++a.start[x + 1], ++a.start[y + 1];
  for (std::size_t i = 0; i < sk.node_count(); ++i) a.start[i + 1] += a.start[i];
  a.to.resize(a.start.back());
  std::vector<std::uint32_t> fill(a.start.begin(), a.start.end() - 1);
  for (auto [x, y] : sk.arcs)
    if (x != y) a.to[fill[x]++] = y, a.to[fill[y]++] = x;
  return a;
}

// Breadth-first from `seeds` over nodes with allowed[n] (seeds included
// whatever their flag); returns hop distance (-1 unreached). O(nodes + arcs).
std::vector<std::int32_t> hops(const Adjacency& adj, std::span<const std::uint32_t> seeds,
                               const std::vector<std::uint8_t>& allowed) {
  std::vector<std::int32_t> d(adj.start.size() - 1, -1);
  std::vector<std::uint32_t> queue;
  for (std::uint32_t s : seeds)
    if (d[s] < 0) d[s] = 0, queue.push_back(s);
  for (std::size_t i = 0; i < queue.size(); ++i)
    for (std::uint32_t m : adj.of(queue[i]))
      if (allowed[m] && d[m] < 0) d[m] = d[queue[i]] + 1, queue.push_back(m);
  return d;
}

// Barycentres of every skeleton node. O(V).
std::vector<Vec> barycentres(const Mesh& mesh, const Skeleton& sk) {
  std::vector<Vec> c(sk.node_count(), Vec(0, 0, 0));
  const PolyMesh& m = mesh.poly();
  for (std::size_t v = 0; v < m.n_vertices(); ++v) c[sk.vertex_node[v]] += m.point(VH(int(v)));
  for (std::size_t n = 0; n < c.size(); ++n)
    if (sk.node_vertex_count[n]) c[n] /= double(sk.node_vertex_count[n]);
  return c;
}

double smoothstep(double x) {
  x = std::clamp(x, 0.0, 1.0);
  return x * x * (3 - 2 * x);
}

Eigen::Vector3d ev(const Vec& p) { return {p[0], p[1], p[2]}; }
Vec ov(const Eigen::Vector3d& p) { return Vec(p[0], p[1], p[2]); }

std::uint32_t checked_vertex(const Mesh& mesh, std::uint32_t v, const char* what) {
  if (v >= mesh.n_vertices())
    throw OutOfRangeError(std::string(what) + " vertex " + std::to_string(v) + " is out of range (" +
                          std::to_string(mesh.n_vertices()) + " vertices)");
  return v;
}

std::uint32_t checked_node(const Mesh& mesh, std::uint32_t v, const char* what) {
  const Skeleton& sk = mesh.structure().skeleton;
  const std::uint32_t n = sk.vertex_node[checked_vertex(mesh, v, what)];
  if (sk.node_kind[n] == NodeKind::Pole)
    throw std::invalid_argument(std::string(what) + " vertex " + std::to_string(v) +
                                " is a pole; place the " + what + " on a rib loop");
  return n;
}

}  // namespace

void PoseGesture::begin(Mesh& mesh, std::uint32_t pin, std::uint32_t pivot, const PoseOptions& options) {
  if (active()) throw std::logic_error("a pose gesture is already active; end or cancel it first");
  const std::uint32_t p = checked_node(mesh, pin, "pin");
  const std::uint32_t q = checked_node(mesh, pivot, "pivot");
  if (p == q)
    throw std::invalid_argument("pin vertex " + std::to_string(pin) + " and pivot vertex " + std::to_string(pivot) +
                                " lie on one rib loop; they must segment the model");
  start(mesh, p, q, pin, pivot, options);
}

void PoseGesture::begin(Mesh& mesh, std::uint32_t pivot, const PoseOptions& options) {
  if (active()) throw std::logic_error("a pose gesture is already active; end or cancel it first");
  if (!(std::isfinite(options.inferred_pin_radii) && options.inferred_pin_radii > 0))
    throw std::invalid_argument("inferred_pin_radii must be positive");
  const std::uint32_t q = checked_node(mesh, pivot, "pivot");
  start(mesh, inferred_pin(mesh, q, pivot, options), q, std::nullopt, pivot, options);
}

void PoseGesture::start(Mesh& mesh, std::uint32_t p, std::uint32_t q, std::optional<std::uint32_t> pin,
                        std::uint32_t pivot, const PoseOptions& options) {
  const std::optional<MirrorPlane> plane =
      options.mirror ? std::optional<MirrorPlane>(checked_plane(*options.mirror)) : std::nullopt;
  std::vector<std::uint32_t> ids;
  std::vector<Vec> pos;
  Segment first = segment(mesh, p, q, options, ids, pos);
  Segment twin;
  bool mirrored = false;
  if (plane) {
    // The twin at the reflected place; skipped when it cannot segment
    // there or its vertices meet the first's (a pose at the plane).
    const std::size_t n_first = ids.size();
    const Skeleton& sk = mesh.structure().skeleton;
    const auto tq = nearest_vertex(mesh, reflect_point(*plane, mesh.point(VH(int(pivot)))));
    const auto tp = pin ? nearest_vertex(mesh, reflect_point(*plane, mesh.point(VH(int(*pin))))) : tq;
    if (tq && tp) {
      try {
        const std::uint32_t twin_q = sk.vertex_node[*tq];
        const std::uint32_t twin_p = pin ? sk.vertex_node[*tp] : inferred_pin(mesh, twin_q, *tq, options);
        if (twin_p != twin_q) {
          twin = segment(mesh, twin_p, twin_q, options, ids, pos);
          const std::uint32_t gen = mark_.next(mesh.n_vertices());
          for (std::size_t k = 0; k < n_first; ++k) mark_[ids[k]] = gen;
          mirrored = true;
          for (std::size_t k = n_first; k < ids.size() && mirrored; ++k) mirrored = mark_[ids[k]] != gen;
        }
      } catch (const std::domain_error&) {  // the twin's pin does not separate, or no loop to infer it on
      } catch (const std::invalid_argument&) {
      }
    }
    if (!mirrored) ids.resize(n_first), pos.resize(n_first), twin = Segment{};
    if (mirrored) {
      const Eigen::Vector3d n(plane->normal[0], plane->normal[1], plane->normal[2]);
      mirror_ = Eigen::Matrix3d::Identity() - 2 * n * n.transpose();
    }
  }
  seg_ = std::move(first);
  twin_ = std::move(twin);
  mirrored_ = mirrored;
  capture_.start(mesh, std::move(ids), std::move(pos));
}

std::uint32_t PoseGesture::inferred_pin(const Mesh& mesh, std::uint32_t q, std::uint32_t pivot,
                                        const PoseOptions& options) {
  const Skeleton& sk = mesh.structure().skeleton;
  const Adjacency adj = adjacency(sk);
  // The bigger side: the neighbour whose component (without q) holds the
  // most vertices.
  std::vector<std::uint8_t> allowed(sk.node_count(), 1);
  allowed[q] = 0;
  std::int64_t best_size = -1;
  std::uint32_t first = q;
  for (std::uint32_t nb : adj.of(q)) {
    const std::uint32_t seed[1] = {nb};
    const std::vector<std::int32_t> d = hops(adj, seed, allowed);
    std::int64_t size = 0;
    for (std::size_t n = 0; n < d.size(); ++n)
      if (d[n] >= 0) size += sk.node_vertex_count[n];
    if (size > best_size) best_size = size, first = nb;
  }
  if (first == q || sk.node_kind[first] != NodeKind::Loop)
    throw std::domain_error("pivot vertex " + std::to_string(pivot) +
                            " has no rib loop beside it on the body's side to place the pin on");
  // Walk rib loops until the skeletal distance reaches the target.
  const std::vector<Vec> c = barycentres(mesh, sk);
  double radius = 0;
  const PolyMesh& m = mesh.poly();
  for (std::size_t v = 0; v < m.n_vertices(); ++v)
    if (sk.vertex_node[v] == q) radius += (m.point(VH(int(v))) - c[q]).norm();
  radius /= double(std::max<std::uint32_t>(1, sk.node_vertex_count[q]));
  const double target = options.inferred_pin_radii * radius;
  std::uint32_t prev = q, cur = first;
  double dist = (c[cur] - c[q]).norm();
  while (dist < target) {
    const auto nbs = adj.of(cur);
    if (nbs.size() != 2) break;
    const std::uint32_t next = nbs[0] == prev ? nbs[1] : nbs[0];
    if (sk.node_kind[next] != NodeKind::Loop || next == q) break;
    dist += (c[next] - c[cur]).norm();
    prev = cur, cur = next;
  }
  return cur;
}

PoseGesture::Segment PoseGesture::segment(const Mesh& mesh, std::uint32_t p, std::uint32_t q,
                                          const PoseOptions& options, std::vector<std::uint32_t>& all_ids,
                                          std::vector<Vec>& all_pos) {
  const Skeleton& sk = mesh.structure().skeleton;
  const std::size_t nodes = sk.node_count();
  const Adjacency adj = adjacency(sk);
  // C: the pivot's side of the pin's node.
  std::vector<std::uint8_t> allowed(nodes, 1);
  allowed[p] = 0;
  const std::uint32_t qs[1] = {q};
  const std::vector<std::int32_t> from_q = hops(adj, qs, allowed);
  bool separates = false;
  for (std::uint32_t nb : adj.of(p)) separates = separates || from_q[nb] < 0;
  if (!separates)
    throw std::domain_error("the rib loop of the pin does not separate the model (the skeleton has a cycle through "
                            "it), so it cannot bound the deformation");
  // T: nodes of C reached from the pin's neighbours without passing the pivot.
  std::vector<std::uint8_t> in_c(nodes, 0);
  for (std::size_t n = 0; n < nodes; ++n) in_c[n] = from_q[n] >= 0;
  std::vector<std::uint8_t> t_allowed = in_c;
  t_allowed[q] = 0;
  std::vector<std::uint32_t> seeds;
  for (std::uint32_t nb : adj.of(p))
    if (in_c[nb] && nb != q) seeds.push_back(nb);
  const std::vector<std::int32_t> from_p_nbs = hops(adj, seeds, t_allowed);
  std::vector<std::uint8_t> in_t(nodes, 0);
  for (std::size_t n = 0; n < nodes; ++n) in_t[n] = from_p_nbs[n] >= 0;

  // The chain pin → pivot: fewest arcs through T.
  std::vector<std::uint8_t> chain_allowed = in_t;
  chain_allowed[q] = 1;
  const std::uint32_t ps[1] = {p};
  const std::vector<std::int32_t> from_p = hops(adj, ps, chain_allowed);
  if (from_p[q] < 0) throw std::logic_error("PoseGesture: the pivot is not reachable from the pin");
  std::vector<std::uint32_t> chain{q};
  while (chain.back() != p) {
    const std::uint32_t cur = chain.back();
    std::uint32_t step = cur;
    for (std::uint32_t nb : adj.of(cur))
      if ((nb == p || in_t[nb]) && from_p[nb] == from_p[cur] - 1) {
        step = nb;
        break;
      }
    chain.push_back(step);
  }
  std::reverse(chain.begin(), chain.end());

  const std::vector<Vec> bary = barycentres(mesh, sk);
  std::vector<double> chain_w(chain.size(), 0);
  {
    std::vector<double> s(chain.size(), 0);
    for (std::size_t i = 1; i < chain.size(); ++i) s[i] = s[i - 1] + (bary[chain[i]] - bary[chain[i - 1]]).norm();
    const double total = s.back();
    for (std::size_t i = 0; i < chain.size(); ++i)
      chain_w[i] = total > 0 ? smoothstep(s[i] / total) : double(i + 1 == chain.size());
    chain_w.front() = 0, chain_w.back() = 1;
  }

  // Slots: 0 = beyond; chain interior nodes; then the other transition nodes.
  std::vector<std::int32_t> node_slot(nodes, -1);
  for (std::size_t n = 0; n < nodes; ++n)
    if (in_c[n] && !in_t[n]) node_slot[n] = 0;
  std::vector<double> slot_w{1};
  std::vector<Vec> slot_b{bary[q]};
  std::vector<std::int32_t> slot_prev{-2}, slot_next{-2};
  std::vector<std::uint8_t> slot_rot{0};
  for (std::size_t i = 1; i + 1 < chain.size(); ++i) {
    node_slot[chain[i]] = std::int32_t(slot_w.size());
    slot_w.push_back(chain_w[i]);
    slot_b.push_back(bary[chain[i]]);
    slot_rot.push_back(options.rotate_ribs && sk.node_kind[chain[i]] == NodeKind::Loop);
  }
  for (std::size_t i = 1; i + 1 < chain.size(); ++i) {
    slot_prev.push_back(i == 1 ? -1 : node_slot[chain[i - 1]]);
    slot_next.push_back(node_slot[chain[i + 1]]);  // the pivot's is slot 0
  }
  // Side nodes of T hang from the chain node they are fewest arcs from;
  // T nodes no chain node reaches (a second arm of a junction pin) blend
  // by their hop distances to pin and pivot.
  {
    std::vector<std::uint32_t> interior(chain.begin() + 1, chain.end() - 1);
    std::vector<std::int32_t> owner(nodes, -1);
    std::vector<std::uint32_t> queue;
    for (std::uint32_t n : interior) owner[n] = node_slot[n], queue.push_back(n);
    for (std::size_t i = 0; i < queue.size(); ++i)
      for (std::uint32_t m : adj.of(queue[i]))
        if (in_t[m] && owner[m] < 0) owner[m] = owner[queue[i]], queue.push_back(m);
    std::vector<std::int32_t> to_q;
    for (std::size_t n = 0; n < nodes; ++n) {
      if (!in_t[n] || node_slot[n] >= 0) continue;
      double w;
      if (owner[n] >= 0) {
        w = slot_w[std::size_t(owner[n])];
      } else {
        if (to_q.empty()) {
          std::vector<std::uint8_t> a = in_t;
          a[q] = 1;
          to_q = hops(adj, qs, a);
        }
        const double hp = from_p[n] >= 0 ? from_p[n] : 1, hq = to_q[n] >= 0 ? to_q[n] : 1;
        w = smoothstep(hp / (hp + hq));
      }
      node_slot[n] = std::int32_t(slot_w.size());
      slot_w.push_back(w);
      slot_b.push_back(bary[n]);
      slot_prev.push_back(-2), slot_next.push_back(-2), slot_rot.push_back(0);
    }
  }

  // One pass over the vertices: group the affected by slot.
  const std::size_t slots = slot_w.size();
  std::vector<std::uint32_t> start(slots + 1, 0);
  const std::size_t nv = mesh.n_vertices();
  for (std::size_t v = 0; v < nv; ++v) {
    const std::int32_t s = node_slot[sk.vertex_node[v]];
    if (s >= 0) ++start[std::size_t(s) + 1];
  }
  for (std::size_t s = 0; s < slots; ++s) start[s + 1] += start[s];
  std::vector<std::uint32_t> ids(start.back());
  std::vector<Vec> pos(start.back());
  {
    std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
    const PolyMesh& m = mesh.poly();
    for (std::size_t v = 0; v < nv; ++v) {
      const std::int32_t s = node_slot[sk.vertex_node[v]];
      if (s < 0) continue;
      const std::uint32_t k = fill[std::size_t(s)]++;
      ids[k] = std::uint32_t(v);
      pos[k] = m.point(VH(int(v)));
    }
  }

  // The segment (nothing above changed the mesh): its slots index the
  // capture's ids after those already there.
  Segment seg;
  seg.pin_node = p, seg.pivot_node = q;
  seg.centre = bary[q];
  seg.pin_centre = ev(bary[p]);
  const std::uint32_t offset = std::uint32_t(all_ids.size());
  for (std::uint32_t& b : start) b += offset;
  all_ids.insert(all_ids.end(), ids.begin(), ids.end());
  all_pos.insert(all_pos.end(), pos.begin(), pos.end());
  seg.slot_begin = std::move(start);
  seg.slot_weight = std::move(slot_w);
  seg.slot_barycentre = std::move(slot_b);
  seg.slot_prev = std::move(slot_prev);
  seg.slot_next = std::move(slot_next);
  seg.slot_rotate = std::move(slot_rot);
  seg.slot_linear.assign(slots, Eigen::Matrix3d::Identity());
  seg.slot_offset.assign(slots, Eigen::Vector3d::Zero());
  seg.slot_centre.assign(slots, Eigen::Vector3d::Zero());
  // Covariance of each turned loop about its barycentre, at begin.
  seg.slot_cov.assign(slots, Eigen::Matrix3d::Zero());
  for (std::size_t s = 1; s < slots; ++s) {
    if (!seg.slot_rotate[s]) continue;
    if (seg.slot_begin[s + 1] - seg.slot_begin[s] < 3) {
      seg.slot_rotate[s] = 0;
      continue;
    }
    for (std::uint32_t k = seg.slot_begin[s]; k < seg.slot_begin[s + 1]; ++k) {
      const Eigen::Vector3d d = ev(all_pos[k] - seg.slot_barycentre[s]);
      seg.slot_cov[s] += d * d.transpose();
    }
  }
  seg.chain = std::move(chain);
  seg.chain_weight = std::move(chain_w);
  return seg;
}

void PoseGesture::update(const Eigen::Matrix4d& transform) {
  capture_.live("PoseGesture::update");
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c)
      if (!std::isfinite(transform(r, c)))
        throw NonFiniteError("pose transform entry (" + std::to_string(r) + ", " + std::to_string(c) +
                             ") is not finite");
  if (transform(3, 0) != 0 || transform(3, 1) != 0 || transform(3, 2) != 0 || transform(3, 3) != 1)
    throw std::invalid_argument("pose transform is not affine: its last row must be 0 0 0 1");
  const Eigen::Matrix3d L = transform.topLeftCorner<3, 3>();
  if (!(L.determinant() > 0))
    throw std::invalid_argument("pose transform's linear part must have a positive determinant (no reflection "
                                "or collapse)");
  const Eigen::Vector3d t = transform.topRightCorner<3, 1>();
  apply(seg_, L, t);
  // The twin's map is the reflection of the first's (M L M, M t; M is its
  // own inverse, and det(M L M) = det L).
  if (mirrored_) apply(twin_, mirror_ * L * mirror_, mirror_ * t);
  capture_.wrote();
}

void PoseGesture::apply(Segment& seg, const Eigen::Matrix3d& L, const Eigen::Vector3d& t) {
  // Polar decomposition L = R S.
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(L, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::Matrix3d R = svd.matrixU() * svd.matrixV().transpose();
  const Eigen::Matrix3d S = svd.matrixV() * svd.singularValues().asDiagonal() * svd.matrixV().transpose();
  const Eigen::AngleAxisd aa(R);
  const std::size_t slots = seg.slot_weight.size();
  const Eigen::Vector3d c = ev(seg.centre);
  // Each slot's map p' = A (p0 - c) + offset, and its barycentre's image.
  for (std::size_t s = 0; s < slots; ++s) {
    const double w = seg.slot_weight[s];
    Eigen::Matrix3d& A = seg.slot_linear[s];
    if (s == 0)
      A = L;
    else
      A = Eigen::AngleAxisd(w * aa.angle(), aa.axis()).toRotationMatrix() *
          ((1 - w) * Eigen::Matrix3d::Identity() + w * S);
    seg.slot_offset[s] = c + (s == 0 ? 1.0 : w) * t;
    seg.slot_centre[s] = A * (ev(seg.slot_barycentre[s]) - c) + seg.slot_offset[s];
  }
  // Rib rotation (§6): turn each chain loop about its barycentre so its
  // best-fit plane is perpendicular to the line joining its neighbours'
  // barycentres. A loop's vertices share one affine map A, so its
  // covariance is A C0 A^T (C0 captured at begin) and the turn folds into
  // the map: no pass over the vertices. Turning about the barycentre keeps
  // it, so the order of the loops does not matter.
  auto centre_of = [&](std::int32_t s) -> const Eigen::Vector3d& {
    return s < 0 ? seg.pin_centre : seg.slot_centre[std::size_t(s)];
  };
  for (std::size_t s = 1; s < slots; ++s) {
    if (!seg.slot_rotate[s]) continue;
    Eigen::Vector3d tangent = centre_of(seg.slot_next[s]) - centre_of(seg.slot_prev[s]);
    const double len = tangent.norm();
    if (!(len > 0)) continue;
    tangent /= len;
    Eigen::Matrix3d& A = seg.slot_linear[s];
    const Eigen::Matrix3d cov = A * seg.slot_cov[s] * A.transpose();
    // The closed-form 3x3 solver: a loop's covariance has its smallest
    // eigenvalue well apart from the other two (a loop is nearly planar).
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es;
    es.computeDirect(cov);
    Eigen::Vector3d normal = es.eigenvectors().col(0);
    if (normal.dot(tangent) < 0) normal = -normal;
    const Eigen::Matrix3d turn = Eigen::Quaterniond::FromTwoVectors(normal, tangent).toRotationMatrix();
    const Eigen::Vector3d& b = seg.slot_centre[s];
    A = turn * A;
    seg.slot_offset[s] = turn * (seg.slot_offset[s] - b) + b;
  }
  PolyMesh& m = capture_.live("PoseGesture::update").poly();
  const std::vector<std::uint32_t>& ids = capture_.ids();
  const std::vector<Vec>& pos = capture_.begin_pos();
  for (std::size_t s = 0; s < slots; ++s) {
    const Eigen::Matrix3d& A = seg.slot_linear[s];
    const Eigen::Vector3d& o = seg.slot_offset[s];
    for (std::uint32_t k = seg.slot_begin[s]; k < seg.slot_begin[s + 1]; ++k)
      m.point(VH(int(ids[k]))) = ov(A * (ev(pos[k]) - c) + o);
  }
}

double PoseGesture::vertex_weight(std::uint32_t v) const {
  const std::vector<std::uint32_t>& ids = capture_.ids();
  for (std::size_t k = 0; k < ids.size(); ++k)
    if (ids[k] == v) {
      const Segment& seg = mirrored_ && k >= seg_.slot_begin.back() ? twin_ : seg_;
      const auto it = std::upper_bound(seg.slot_begin.begin(), seg.slot_begin.end(), std::uint32_t(k));
      return seg.slot_weight[std::size_t(it - seg.slot_begin.begin()) - 1];
    }
  return 0;
}

// --- touch form --------------------------------------------------------------

void PoseTouchGesture::begin(Mesh& mesh, PickIndex& index, const Camera& camera, std::optional<TouchSample> pin,
                             TouchSample pivot, TouchSample a0, TouchSample b0, const PoseOptions& options) {
  if (pose_.active()) throw std::logic_error("a pose gesture is already active; end or cancel it first");
  const Camera checked = checked_camera(camera);
  std::vector<TouchSample> samples{pivot, a0, b0};
  if (pin) samples.push_back(*pin);
  for (TouchSample& s : samples) s.t = 0;  // times are not used here
  check_samples(samples, samples.size(), "pose touches");
  if (std::hypot(b0.x - a0.x, b0.y - a0.y) < 1)
    throw std::invalid_argument("the two fingers of the pose gesture must be at least a pixel apart");
  index.sync(mesh);
  auto pick = [&](const TouchSample& s, const char* what) {
    const auto v = pick_vertex(mesh, index, checked, s.x, s.y, options.pick_pixels);
    if (!v)
      throw std::domain_error(std::string("no visible vertex under the ") + what + " touch (" + std::to_string(s.x) +
                              ", " + std::to_string(s.y) + ")");
    return v->vertex;
  };
  const std::uint32_t pivot_v = pick(pivot, "pivot");
  if (pin) {
    const std::uint32_t pin_v = pick(*pin, "pin");
    pose_.begin(mesh, pin_v, pivot_v, options);
  } else {
    pose_.begin(mesh, pivot_v, options);
  }
  camera_ = checked;
  a0_ = a0, b0_ = b0;
}

Eigen::Matrix4d PoseTouchGesture::transform_for(TouchSample a, TouchSample b) const {
  if (!pose_.active()) throw std::logic_error("PoseTouchGesture without begin");
  if (!(std::isfinite(a.x) && std::isfinite(a.y) && std::isfinite(b.x) && std::isfinite(b.y)))
    throw NonFiniteError("a pose touch sample is not finite");
  const double dx0 = b0_.x - a0_.x, dy0 = b0_.y - a0_.y, dx = b.x - a.x, dy = b.y - a.y;
  const double len = std::hypot(dx, dy);
  if (!(len > 0)) throw std::invalid_argument("the two fingers of the pose gesture are on one point");
  // Screen y points down, so a growing atan2 is a clockwise twist on
  // screen: a turn by that angle about the view direction (into the scene).
  const double angle = std::atan2(dy, dx) - std::atan2(dy0, dx0);
  const double scale = len / std::hypot(dx0, dy0);
  const Vec c = pose_.centre();
  const Vec pan = on_view_plane(camera_, 0.5 * (a.x + b.x), 0.5 * (a.y + b.y), c) -
                  on_view_plane(camera_, 0.5 * (a0_.x + b0_.x), 0.5 * (a0_.y + b0_.y), c);
  const Vec axis = view_direction(camera_);
  Eigen::Matrix4d M = Eigen::Matrix4d::Identity();
  M.topLeftCorner<3, 3>() = scale * Eigen::AngleAxisd(angle, ev(axis)).toRotationMatrix();
  M.topRightCorner<3, 1>() = ev(pan);
  return M;
}

void PoseTouchGesture::update(TouchSample a, TouchSample b) { pose_.update(transform_for(a, b)); }

}  // namespace pam
