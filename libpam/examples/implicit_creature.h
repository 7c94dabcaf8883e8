// libpam/examples — a branching creature the project makes itself: a smooth
// union of an ellipsoid body, a head, a tail and legs (signed distances
// blended with a polynomial smooth minimum), polygonised by marching
// tetrahedra. It is the built-in input of the conversion demo (§4) and of
// tests and benchmarks that must not depend on fetched meshes.
#pragma once

#include "convert/scalar_field.h"

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace pam {

struct CreatureOptions {
  std::uint32_t legs = 4;  // 0..8, in pairs along the body (an odd count adds one under the belly)
  std::uint32_t resolution =
      64;  // grid cells along the body's length (24..2000; coarser grids break legs off)
};

// Optional extra parts for the tip finder's evaluation (all off by default:
// the creature above). A separate struct so CreatureOptions' brace
// initialisations stay complete.
struct CreatureFeatures {
  bool ears = false;  // two short cones on the head
  bool snout =
      false;  // a short, wide muzzle in front of the head (its end replaces the head's tip)
  bool stubby_legs = false;  // short, wide legs (length about twice their radius)
  bool close_legs =
      false;  // the leg pairs bunched together along the body (neighbours a leg radius apart)
  bool flat_bump = false;  // a low, wide hump on the back: no protrusion (bump_top gives its top)
};

// The creature's tips: head (or snout), tail, ears and one per leg (the
// protrusions a skeleton should end in), in model coordinates.
std::vector<Eigen::Vector3d> creature_tips(const CreatureOptions& options,
                                           const CreatureFeatures& features = {});

// The top of the flat bump (features.flat_bump), where no tip belongs.
Eigen::Vector3d creature_bump_top();

// Closed, oriented (outward), manifold triangle mesh of one component and
// genus 0. Triangles grow like resolution^2 (about 6 r^2 with four legs). Throws
// std::invalid_argument for options out of range. Cost O(resolution^3).
TriangleMesh make_creature(const CreatureOptions& options, const CreatureFeatures& features = {});

}  // namespace pam
