// libpam/rig — the rig of §5 as one value: the joint hierarchy S, the
// animation skeleton A, the skin weights and the rest positions they were
// made for. A Rig copies what it needs, so the mesh may change or go away.
#pragma once

#include "mesh/mesh.h"
#include "rig/animation_skeleton.h"
#include "rig/skin_weights.h"

#include <Eigen/Geometry>

#include <cstdint>
#include <limits>
#include <vector>

namespace pam {

// RigOptions and kRigCentreRoot: see rig/animation_skeleton.h.

struct Rig {
  JointHierarchy hierarchy;
  AnimationSkeleton skeleton;
  SkinWeights weights;
  std::vector<double> rest;  // 3 per vertex

  std::size_t joint_count() const { return skeleton.joint_node.size(); }
  std::size_t vertex_count() const { return weights.joints.size(); }
};

// Throws OutOfRangeError for a root_vertex that is not a vertex of `pam`
// (nor kRigCentreRoot) and std::invalid_argument for an angle outside
// (0, 180]. O(1).
void check_rig_options(const Mesh& pam, const RigOptions& options);

// Build the rig of a closed, valid PAM (the caller validates it). Throws
// OutOfRangeError for a root_vertex that is not a vertex (nor
// kRigCentreRoot) and std::invalid_argument for an angle outside (0, 180].
// Cost O(V + nodes log nodes).
Rig make_rig(const Mesh& pam, const RigOptions& options = {});

// Linear blend skinning of the rig's rest positions (§5, Figure 3 right)
// with one local rotation per joint (normalised here), composed parent
// first: 3 doubles per vertex. Throws std::invalid_argument for a wrong
// count. O(V + joints).
std::vector<double> pose_rig(const Rig& rig, const std::vector<Eigen::Quaterniond>& rotations);

}  // namespace pam
