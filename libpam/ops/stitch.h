// libpam/ops — closing an open PAM by stitching two of its boundary loops
// together (§3.1): their rib edges are identified pairwise.
#pragma once

#include "journal/journal.h"
#include "mesh/mesh.h"
#include "ops/remove_elements.h"

#include <string>
#include <utility>
#include <vector>

namespace pam {

// Stitch the boundary loop of `first` to the boundary loop of `second`
// (boundary half-edges of two different loops with equal edge counts, all
// ribs). Vertex i of the first loop (in loop order from first's origin)
// meets vertex (rotation - i) mod n of the second (from second's origin),
// so orientations agree; merged vertices move to their midpoints and keep
// the first loop's ids. Changes: removes the second loop's vertices and
// edges (ids kept dense, moves reported); one journal step.
// Cost O(loops + their stars). Errors: std::invalid_argument (not boundary
// half-edges, the same loop, different lengths, spines) or
// std::domain_error (the stitch would join two vertices twice or pinch a
// vertex); the mesh is then unchanged.
Renumbering stitch_boundaries(Mesh& mesh, Journal* journal, HH first, HH second, int rotation = 0);

// The low-level zip behind stitching (and behind removing a branch at a
// junction): boundary half-edge kept[i] (u -> v) and gone[i] (v' -> u') are
// identified once each dead vertex of `merges` (dead, keep) has merged into
// its keep (pairs meet at their midpoint; vertices on both half-edges stay).
// The pairs must close every boundary loop they touch. Errors as
// stitch_boundaries (std::domain_error); the mesh is then unchanged.
Renumbering zip_boundary(Mesh& mesh, Journal* journal, const std::vector<HH>& kept,
                         const std::vector<HH>& gone, const std::vector<std::pair<VH, VH>>& merges,
                         const std::string& name);

}  // namespace pam
