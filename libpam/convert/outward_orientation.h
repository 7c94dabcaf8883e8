// libpam/convert — each closed part of the conversion's input faces
// outward (§4 takes faces counter-clockwise from outside; the PAM's faces
// follow the input's): a part whose signed volume is negative is inside
// out, and is converted as if its faces were flipped.
#pragma once

#include "convert/triangle_topology.h"

#include <cstdint>
#include <vector>

namespace pam {

// The signed volume of every connected part (topology.triangle_component),
// Σ (a − o)·((b − o)×(c − o)) / 6 about the part's first vertex o: positive
// when its faces point outward. Preconditions: `topology` is
// analyse_triangles(mesh) (closed, consistently oriented parts). Changes
// nothing. Cost O(m).
std::vector<double> part_signed_volumes(const TriangleMesh& mesh, const TriangleTopology& topology);

// Flip every triangle (swap corners 1 and 2) of each part with a negative
// signed volume, updating `topology` to match (corner_edge; the edges and
// parts stay), and return the ids of the parts flipped (ascending).
// Preconditions as part_signed_volumes. A part inside another (a cavity,
// rightly facing inward) is judged on its own and would be flipped too.
// Cost O(m). No errors.
std::vector<std::uint32_t> orient_outward(TriangleMesh& mesh, TriangleTopology& topology);

}  // namespace pam
