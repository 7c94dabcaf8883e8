// libpam/ops — closing an open PAM by stitching two of its boundary loops
// together (§3.1): their rib edges are identified pairwise.
#pragma once

#include "journal/journal.h"
#include "mesh/mesh.h"
#include "ops/remove_elements.h"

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

}  // namespace pam
