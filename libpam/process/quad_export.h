// libpam/process — the quad mesh for tools that dislike poles (§5 "Pole
// Quadrangulation", Figure 10): pole quadrangulation followed by uniform
// Catmull-Clark levels.
#pragma once

#include "mesh/build_mesh.h"
#include "mesh/mesh.h"

#include <cstdint>

namespace pam {

// The defaults of quad export: the one place they are written.
struct QuadOptions {
  std::uint32_t catmull_clark_levels = 1;  // 0..kMaxQuadLevels; from 1 on no triangle is left
  bool limit_positions = false;            // vertices on the limit surface (levels >= 1)
};

inline constexpr std::uint32_t kMaxQuadLevels = 4;

// std::invalid_argument naming an option out of range (levels above
// kMaxQuadLevels, limit positions with 0 levels). O(1).
void check_quad_options(const QuadOptions& options);

// Every pole of valence >= 5 quadrangulated, then the Catmull-Clark levels.
// `pam` must be a closed, valid PAM (the caller validates it) and is not
// changed. Throws std::invalid_argument for options out of range (levels
// above kMaxQuadLevels, limit positions with 0 levels). Cost
// O(4^levels * faces).
PolygonArrays quad_mesh(const Mesh& pam, const QuadOptions& options = {});

}  // namespace pam
