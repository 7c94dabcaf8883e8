// libpam/rig — the rig of §5 ("Skeleton Abstraction and Skinning"): the
// joint hierarchy S (every node of the line skeleton, a tree by
// breadth-first traversal from a chosen root's rib loop) and the animation
// skeleton A (S with the joints straighter than a threshold collapsed).
#pragma once

#include "mesh/mesh.h"

#include <cstdint>
#include <limits>
#include <vector>

namespace pam {

// RigOptions::root_vertex for the centre of the line skeleton
// (skeleton_centre_vertex).
inline constexpr std::uint32_t kRigCentreRoot = std::numeric_limits<std::uint32_t>::max();

// The defaults of the rig: the one place they are written (pam.h's
// pam_rig_options_init, the bindings and the CLI read them from here).
struct RigOptions {
  std::uint32_t root_vertex = kRigCentreRoot;  // a vertex of the root's node
  double straight_angle_degrees = 164.0;       // §5: joints straighter than this collapse
  std::uint32_t branch_collapses = 2;          // §5: collapses allowed at a branching joint
};


struct JointHierarchy {
  std::vector<std::int32_t> parent;      // per skeleton node; -1 for the root
  std::vector<std::uint32_t> order;      // nodes in breadth-first order (root first)
  std::vector<OpenMesh::Vec3d> position; // node barycentres
  std::vector<double> parent_distance;   // |position - parent's position| (0 for the root)
  std::uint32_t root = 0;
};

// S: a breadth-first tree over the line skeleton from the node holding
// `root_vertex` (its rib loop, or the pole itself). Regions that close a
// cycle (handles) are left out of the tree. Throws std::out_of_range for a
// bad vertex id, std::logic_error if the mesh is not a labelled PAM.
// Cost O(V + nodes).
JointHierarchy joint_hierarchy(const Mesh& pam, std::uint32_t root_vertex);

// A sane default root: a vertex of the skeleton's centre, the rib loop whose
// largest distance along the skeleton (node to node, through the arcs) to
// any other node is smallest; for a figure that is its torso, so every limb
// hangs off the root as its own chain. On a tree this is exact (two farthest-
// node sweeps); with handles the cycles are measured as they are. For a
// mesh in several parts, the centre of the part holding vertex 0. Throws
// std::logic_error if the mesh is not a labelled PAM. Cost O(V + nodes log nodes).
std::uint32_t skeleton_centre_vertex(const Mesh& pam);

struct AnimationSkeleton {
  std::vector<std::uint32_t> joint_node;  // the S node of each joint of A (root first)
  std::vector<std::int32_t> parent;       // per joint of A; -1 for the root
  std::vector<std::int32_t> node_joint;   // per S node: its joint in A, or -1 if collapsed
};

// A: keeps the root, every leaf, every branching joint and every node whose
// angle between the directions to its parent and to its child is below
// `straight_angle_degrees` (default 164°, the paper's), collapsing the rest.
// A branching joint is moved up to `branch_collapses` nodes towards the root
// along a chain (§5: "for joints with more children, we allow a fixed number
// of collapses", which pulls branch points off the surface). Throws
// std::invalid_argument for an angle outside (0, 180]. O(nodes).
AnimationSkeleton animation_skeleton(
    const JointHierarchy& S, double straight_angle_degrees = RigOptions{}.straight_angle_degrees,
    std::uint32_t branch_collapses = RigOptions{}.branch_collapses);

}  // namespace pam
