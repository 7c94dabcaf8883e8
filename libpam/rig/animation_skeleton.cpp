// libpam/rig — joint hierarchy and animation skeleton (§5).
#include "rig/animation_skeleton.h"

#include <cmath>
#include <deque>
#include <numbers>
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
