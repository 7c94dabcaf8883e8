// libpam/rig — posing by linear blend skinning (§5, Figure 3 right): joint
// rotations on the animation skeleton A, composed down the hierarchy, each
// about its joint's rest position, blended per vertex by its skin weights.
#pragma once

#include "rig/skin_weights.h"

#include <Eigen/Geometry>

#include <vector>

namespace pam {

// World transforms of A's joints for local rotations (one per joint, about
// the joint's rest position, composed parent first). Throws
// std::invalid_argument if the count differs from A's joints. O(joints).
std::vector<Eigen::Isometry3d> joint_transforms(const JointHierarchy& S, const AnimationSkeleton& A,
                                                const std::vector<Eigen::Quaterniond>& rotations);

// Posed vertex positions (3 per vertex): sum_k w_k T_{j_k} x. O(V).
std::vector<double> pose_vertices(const Mesh& pam, const SkinWeights& weights,
                                  const std::vector<Eigen::Isometry3d>& transforms);

// The same blend over given rest positions (3 per vertex, one weight record
// each), as a Rig keeps them. O(V).
std::vector<double> pose_positions(const std::vector<double>& rest, const SkinWeights& weights,
                                   const std::vector<Eigen::Isometry3d>& transforms);

}  // namespace pam
