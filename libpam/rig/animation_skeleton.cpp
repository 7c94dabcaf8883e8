// libpam/rig — joint hierarchy and animation skeleton (§5).
#include "rig/animation_skeleton.h"

#include <cmath>
#include <deque>
#include <limits>
#include <numbers>
#include <queue>
#include <stdexcept>
#include <string>

namespace pam {

JointHierarchy joint_hierarchy(const Mesh& pam, std::uint32_t root_vertex) {
  if (root_vertex >= pam.n_vertices())
    throw std::out_of_range("root vertex " + std::to_string(root_vertex) + " does not exist");
  const Skeleton& sk = pam.structure().skeleton;
  const std::size_t n = sk.node_count();
  std::vector<std::vector<std::uint32_t>> adj(n);
  for (const auto& a : sk.arcs)
    if (a[0] != a[1]) adj[a[0]].push_back(a[1]), adj[a[1]].push_back(a[0]);
  JointHierarchy S;
  S.position = pam.node_positions();
  S.parent.assign(n, -2);  // -2: not reached yet
  S.parent_distance.assign(n, 0);
  S.root = sk.vertex_node[root_vertex];
  S.parent[S.root] = -1;
  std::deque<std::uint32_t> queue{S.root};
  while (!queue.empty()) {
    const std::uint32_t u = queue.front();
    queue.pop_front();
    S.order.push_back(u);
    for (std::uint32_t w : adj[u])
      if (S.parent[w] == -2) {
        S.parent[w] = std::int32_t(u);
        S.parent_distance[w] = (S.position[w] - S.position[u]).norm();
        queue.push_back(w);
      }
  }
  for (std::size_t v = 0; v < n; ++v)
    if (S.parent[v] == -2) S.parent[v] = -1;  // another part of the model: a root of its own
  return S;
}

namespace {

// Distances along the skeleton from `from` to every node (Dijkstra over the
// arcs, lengths between node barycentres); unreachable nodes stay infinite.
std::vector<double> skeleton_distances(const std::vector<std::vector<std::pair<std::uint32_t, double>>>& adj,
                                       std::uint32_t from) {
  std::vector<double> d(adj.size(), std::numeric_limits<double>::infinity());
  using Item = std::pair<double, std::uint32_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
  d[from] = 0;
  queue.push({0, from});
  while (!queue.empty()) {
    const auto [du, u] = queue.top();
    queue.pop();
    if (du > d[u]) continue;
    for (const auto& [w, len] : adj[u])
      if (du + len < d[w]) queue.push({d[w] = du + len, w});
  }
  return d;
}

std::uint32_t farthest(const std::vector<double>& d) {
  std::uint32_t best = 0;
  for (std::uint32_t v = 0; v < d.size(); ++v)
    if (std::isfinite(d[v]) && (!std::isfinite(d[best]) || d[v] > d[best])) best = v;
  return best;
}

}  // namespace

std::uint32_t skeleton_centre_vertex(const Mesh& pam) {
  const Skeleton& sk = pam.structure().skeleton;
  const std::vector<OpenMesh::Vec3d> position = pam.node_positions();
  std::vector<std::vector<std::pair<std::uint32_t, double>>> adj(sk.node_count());
  for (const auto& a : sk.arcs)
    if (a[0] != a[1]) {
      const double len = (position[a[0]] - position[a[1]]).norm();
      adj[a[0]].push_back({a[1], len});
      adj[a[1]].push_back({a[0], len});
    }
  // The two ends of the skeleton's longest path, then the node whose larger
  // distance to them is smallest (the tree's centre). Rib loops only: a
  // pole is a tip, never a sensible root unless the part is one fan pair.
  const std::uint32_t a = farthest(skeleton_distances(adj, sk.vertex_node[0]));
  const std::vector<double> da = skeleton_distances(adj, a);
  const std::vector<double> db = skeleton_distances(adj, farthest(da));
  std::uint32_t centre = sk.vertex_node[0];
  double best = std::numeric_limits<double>::infinity();
  for (std::uint32_t v = 0; v < sk.node_count(); ++v) {
    const double e = std::max(da[v], db[v]);
    if (sk.node_kind[v] != NodeKind::Pole && e < best) best = e, centre = v;
  }
  for (std::uint32_t v = 0; v < pam.n_vertices(); ++v)
    if (sk.vertex_node[v] == centre) return v;
  return 0;
}

AnimationSkeleton animation_skeleton(const JointHierarchy& S, double straight_angle_degrees,
                                     std::uint32_t branch_collapses) {
  if (!(straight_angle_degrees > 0 && straight_angle_degrees <= 180))
    throw std::invalid_argument("the straight angle must be in (0, 180] degrees");
  const std::size_t n = S.parent.size();
  std::vector<std::uint32_t> children(n, 0), only_child(n, 0);
  for (std::size_t v = 0; v < n; ++v)
    if (S.parent[v] >= 0) ++children[std::size_t(S.parent[v])], only_child[std::size_t(S.parent[v])] = std::uint32_t(v);
  const double cos_straight = std::cos(straight_angle_degrees * std::numbers::pi / 180);
  // Branch joints: collapsed up to branch_collapses times into the chain
  // above them; the node where the walk stops carries the branch.
  std::vector<std::uint8_t> branch_here(n, 0), collapsed(n, 0);
  for (std::uint32_t v : S.order) {
    if (S.parent[v] < 0 || children[v] < 2) continue;
    std::uint32_t at = v;
    for (std::uint32_t k = 0; k < branch_collapses; ++k) {
      const std::int32_t p = S.parent[at];
      if (p < 0 || S.parent[std::size_t(p)] < 0 || children[std::size_t(p)] != 1 || branch_here[std::size_t(p)]) break;
      at = std::uint32_t(p);
    }
    if (at != v) collapsed[v] = 1;
    branch_here[at] = 1;
  }
  AnimationSkeleton A;
  A.node_joint.assign(n, -1);
  for (std::uint32_t v : S.order) {
    bool keep = S.parent[v] < 0 || children[v] == 0 || branch_here[v] || (children[v] >= 2 && !collapsed[v]);
    if (!keep && !collapsed[v]) {
      // The angle at v between the parent and the child: straighter than the
      // threshold (cos below cos_straight) collapses.
      const OpenMesh::Vec3d a = S.position[std::size_t(S.parent[v])] - S.position[v], b = S.position[only_child[v]] - S.position[v];
      const double la = a.norm(), lb = b.norm();
      keep = la > 0 && lb > 0 && OpenMesh::dot(a, b) / (la * lb) > cos_straight;
    }
    if (!keep) continue;
    // Parent joint: the nearest kept ancestor (BFS order visits it first).
    std::int32_t up = S.parent[v];
    while (up >= 0 && A.node_joint[std::size_t(up)] < 0) up = S.parent[std::size_t(up)];
    A.node_joint[v] = std::int32_t(A.joint_node.size());
    A.joint_node.push_back(v);
    A.parent.push_back(up >= 0 ? A.node_joint[std::size_t(up)] : -1);
  }
  return A;
}

}  // namespace pam
