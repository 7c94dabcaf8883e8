// libpam/rig — linear blend skinning (§5).
#include "rig/pose_skin.h"

#include <stdexcept>

namespace pam {

std::vector<Eigen::Isometry3d> joint_transforms(const JointHierarchy& S, const AnimationSkeleton& A,
                                                const std::vector<Eigen::Quaterniond>& rotations) {
  if (rotations.size() != A.joint_node.size())
    throw std::invalid_argument("one rotation per joint of the animation skeleton is needed");
  std::vector<Eigen::Isometry3d> world(A.joint_node.size());
  // Joints are stored parents first (breadth-first order of S).
  for (std::size_t j = 0; j < A.joint_node.size(); ++j) {
    const OpenMesh::Vec3d& b = S.position[A.joint_node[j]];
    const Eigen::Vector3d rest(b[0], b[1], b[2]);
    const Eigen::Isometry3d local =
        Eigen::Translation3d(rest) * Eigen::Isometry3d(rotations[j].normalized()) * Eigen::Translation3d(-rest);
    world[j] = A.parent[j] >= 0 ? world[std::size_t(A.parent[j])] * local : local;
  }
  return world;
}

std::vector<double> pose_vertices(const Mesh& pam, const SkinWeights& w, const std::vector<Eigen::Isometry3d>& T) {
  return pose_positions(flat_positions(pam), w, T);
}

std::vector<double> pose_positions(const std::vector<double>& rest, const SkinWeights& w,
                                   const std::vector<Eigen::Isometry3d>& T) {
  if (rest.size() != 3 * w.joints.size())
    throw std::invalid_argument("one weight record per rest position is needed");
  std::vector<double> out(rest.size());
  for (std::size_t v = 0; v < w.joints.size(); ++v) {
    const Eigen::Vector3d x(rest[3 * v], rest[3 * v + 1], rest[3 * v + 2]);
    Eigen::Vector3d y = Eigen::Vector3d::Zero();
    for (int k = 0; k < 4; ++k)
      if (w.weights[v][std::size_t(k)] > 0) y += w.weights[v][std::size_t(k)] * (T.at(w.joints[v][std::size_t(k)]) * x);
    for (int c = 0; c < 3; ++c) out[3 * v + std::size_t(c)] = y[c];
  }
  return out;
}

}  // namespace pam
