// libpam/rig — skin weights (§5).
#include "rig/skin_weights.h"

#include <algorithm>

namespace pam {

SkinWeights skin_weights(const Mesh& pam, const JointHierarchy& S, const AnimationSkeleton& A) {
  const std::size_t n = S.parent.size();
  // Upward: the bone's start U and the arc length from it (BFS order has
  // parents first); downward: the bone's end L and the arc length to it
  // (reverse order has children first).
  std::vector<std::int32_t> up(n, -1), down(n, -1), child(n, -1);
  std::vector<std::uint32_t> children(n, 0);
  for (std::size_t v = 0; v < n; ++v)
    if (S.parent[v] >= 0) ++children[std::size_t(S.parent[v])];
  std::vector<double> du(n, 0), dl(n, 0);
  for (std::uint32_t v : S.order) {
    if (S.parent[v] >= 0) child[std::size_t(S.parent[v])] = std::int32_t(v);
    if (A.node_joint[v] >= 0) {
      up[v] = std::int32_t(v);
    } else if (S.parent[v] >= 0) {
      up[v] = up[std::size_t(S.parent[v])];
      du[v] = du[std::size_t(S.parent[v])] + S.parent_distance[v];
    }
  }
  for (auto it = S.order.rbegin(); it != S.order.rend(); ++it) {
    const std::uint32_t v = *it;
    // A collapsed branch node (several children) blends with no single
    // bone below it.
    if (A.node_joint[v] >= 0 || child[v] < 0 || children[v] != 1) continue;
    const std::size_t c = std::size_t(child[v]);
    down[v] = A.node_joint[c] >= 0 ? std::int32_t(c) : down[c];
    dl[v] = S.parent_distance[c] + (A.node_joint[c] >= 0 ? 0 : dl[c]);
  }
  // Weights per node.
  std::vector<std::array<std::uint32_t, 4>> node_joints(n);
  std::vector<std::array<double, 4>> node_weights(n);
  for (std::size_t v = 0; v < n; ++v) {
    std::array<std::pair<double, std::uint32_t>, 3> w{};
    int k = 0;
    const std::int32_t U = up[v] >= 0 ? up[v] : std::int32_t(S.order.front());
    const std::uint32_t ju = std::uint32_t(std::max(0, A.node_joint[std::size_t(U)]));
    const double t = down[v] >= 0 && du[v] + dl[v] > 0 ? du[v] / (du[v] + dl[v]) : 0.0;
    double wp = std::max(0.0, 0.5 - t), wl = std::max(0.0, t - 0.5);
    const std::int32_t jp = A.parent[ju];
    if (jp < 0) wp = 0;  // the root has no parent bone
    w[k++] = {1 - wp - wl, ju};
    if (wp > 0) w[k++] = {wp, std::uint32_t(jp)};
    if (wl > 0) w[k++] = {wl, std::uint32_t(A.node_joint[std::size_t(down[v])])};
    std::sort(w.begin(), w.begin() + k, [](const auto& a, const auto& b) { return a.first > b.first; });
    node_joints[v] = {0, 0, 0, 0};
    node_weights[v] = {0, 0, 0, 0};
    for (int i = 0; i < k; ++i) node_joints[v][std::size_t(i)] = w[std::size_t(i)].second, node_weights[v][std::size_t(i)] = w[std::size_t(i)].first;
  }
  SkinWeights out;
  const std::vector<std::uint32_t>& vn = pam.structure().skeleton.vertex_node;
  out.joints.resize(vn.size());
  out.weights.resize(vn.size());
  for (std::size_t v = 0; v < vn.size(); ++v) out.joints[v] = node_joints[vn[v]], out.weights[v] = node_weights[vn[v]];
  return out;
}

}  // namespace pam
