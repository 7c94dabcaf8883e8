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
  std::uint32_t legs = 4;         // 0..8, in pairs along the body (an odd count adds one under the belly)
  std::uint32_t resolution = 64;  // grid cells along the body's length (24..2000; coarser grids break legs off)
};

// The creature's tips: head, tail and one per leg (the protrusions a
// skeleton should end in), in model coordinates.
std::vector<Eigen::Vector3d> creature_tips(const CreatureOptions& options);

// Closed, oriented (outward), manifold triangle mesh of one component and
// genus 0. Triangles grow like resolution^2 (about 6 r^2 with four legs). Throws
// std::invalid_argument for options out of range. Cost O(resolution^3).
TriangleMesh make_creature(const CreatureOptions& options);

}  // namespace pam
