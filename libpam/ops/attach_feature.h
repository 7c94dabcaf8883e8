// libpam/ops — closing an open PAM with a PAM feature (§3.1, Figure 5c):
// glue a second PAM's boundary loop of rib edges to a boundary loop.
#pragma once

#include "journal/journal.h"
#include "mesh/mesh.h"

#include <vector>

namespace pam {

struct AttachResult {
  std::vector<VH> feature_vertices;  // mesh id of every feature vertex (by feature id)
  std::size_t refinements = 0;       // feature co-regions refined or contracted to match
};

// Attach `feature` (a labelled open PAM with exactly one boundary loop, of
// rib edges) to the boundary loop through boundary half-edge `boundary`.
// Feature boundary vertex i (in its loop order, starting at its smallest
// half-edge) meets target loop vertex (rotation - i) mod n, so orientations
// agree. When the loops' rib counts differ, the feature's co-regions that
// reach its loop are refined at their midpoints (feature smaller) or
// contracted (feature larger) until they match, one edge per step, so odd
// differences work too; the target is never changed beyond the gluing.
// Feature positions are used as given (place the feature first).
// Changes: appends the feature's non-boundary vertices, its edges and faces
// (and the refinements' elements); one journal step.
// Cost O(feature + loop). Errors: std::invalid_argument naming the problem
// (not a boundary, no or several feature loops, spines on a loop, a loop
// whose co-regions cannot be refined); the mesh is then unchanged.
AttachResult attach_feature(Mesh& mesh, Journal* journal, HH boundary, const Mesh& feature,
                            int rotation = 0);

}  // namespace pam
