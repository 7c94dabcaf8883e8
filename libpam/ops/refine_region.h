// libpam/ops — refining a region (§3.1, Figure 5a): a vertex on every spine
// edge of the region, joined into a new rib loop, so the region becomes two.
#pragma once

#include "journal/journal.h"
#include "mesh/mesh.h"

#include <vector>

namespace pam {

struct RefineRegionResult {
  std::vector<VH> new_vertices;  // one per face of the region, in ring order
};

// Refine the region (polar fan or annular ring) containing `face`.
// Each new vertex sits at parameter t along its spine edge, measured from
// the region's rib loop for a polar region and from the side holding the
// region's smallest vertex id for an annular one.
// Preconditions: a labelled PAM; t finite in (0, 1).
// Changes: adds n vertices, 2n edges and n faces (n = faces in the region),
// all appended after the existing ids, which keep their numbers; records one
// LocalPatchStep when `journal` is not null.
// Cost: O(n + sum of the stars of the region's vertices); no full pass.
// Errors: std::invalid_argument (bad face, t out of range) or
// std::domain_error (the face's region is not a closed ring or fan; the mesh
// is left as it was).
RefineRegionResult refine_region(Mesh& mesh, Journal* journal, FH face, double t = 0.5);

// The faces of the region containing `face`, walking across spine edges
// (O(region)); empty when the walk does not close into a ring or fan.
// For each face, `ribs[i]` is a rib half-edge of faces[i] such that
// ribs[i+1] = next(opposite(next(ribs[i]))) around the ring.
struct RegionWalk {
  std::vector<FH> faces;
  std::vector<HH> ribs;
  bool polar = false;
};
RegionWalk walk_region(const Mesh& mesh, FH face);

}  // namespace pam
