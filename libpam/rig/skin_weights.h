// libpam/rig — skin weights from distances along the joint hierarchy (§5).
//
// Every S node lies on one bone of A, from its nearest kept ancestor U to
// the next kept joint L below it, at arc length t in [0, 1] along S. The
// vertices of its rib loop follow U fully in the middle of the bone and
// blend half and half with U's parent joint at U (t = 0) and with L at L
// (t = 1), linearly in between: weights are continuous along the model.
#pragma once

#include "rig/animation_skeleton.h"

#include <array>
#include <cstdint>
#include <vector>

namespace pam {

struct SkinWeights {
  // Per vertex: up to 4 joints of A with weights, sorted by decreasing
  // weight, summing to 1; unused slots have joint 0 and weight 0.
  std::vector<std::array<std::uint32_t, 4>> joints;
  std::vector<std::array<double, 4>> weights;
};

// Weights for every vertex of `pam` (the mesh S and A were made from).
// O(V + nodes).
SkinWeights skin_weights(const Mesh& pam, const JointHierarchy& S, const AnimationSkeleton& A);

}  // namespace pam
