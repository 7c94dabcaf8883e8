// libpam/ops — refining a co-region (§3.1, Figure 5b): a vertex on every rib
// edge of the co-region, joined by new spine edges, so it becomes two.
#pragma once

#include "journal/journal.h"
#include "mesh/mesh.h"

#include <vector>

namespace pam {

struct RefineCoregionResult {
  std::vector<VH> new_vertices;  // one per rib edge of the co-region, in walk order
};

// The faces of the co-region containing `face` (faces joined across ribs):
// a chain from fan triangle to fan triangle, or a closed ring of quads.
// ribs[i] is the rib half-edge of faces[i] leading to faces[i+1] (for a
// chain, ribs has one entry fewer than faces). O(co-region).
// On an open PAM a chain may end at a boundary rib instead of a second fan
// triangle: then `open_end` is set and ribs has as many entries as faces
// (the last rib is the boundary one).
struct CoregionWalk {
  std::vector<FH> faces;
  std::vector<HH> ribs;
  bool closed = false;
  bool open_end = false;
};
CoregionWalk walk_coregion(const Mesh& mesh, FH face);

// Refine the co-region containing `face`: each of its rib edges is split at
// parameter t, measured along the rib from the co-region's side that holds
// the smallest vertex id; quads are split in two by a new spine, fan
// triangles by a new spine to their pole (its valence grows by one).
// Preconditions: a labelled PAM; t finite in (0, 1).
// Changes: adds r vertices, and r + f edges and f faces (r ribs, f faces in
// the co-region), appended after the existing ids; one LocalPatchStep.
// Cost: O(co-region + stars of its vertices).
// Errors: std::invalid_argument (bad face or t), std::domain_error (not a
// chain or ring of ring quads and fan triangles); the mesh is left as it was.
RefineCoregionResult refine_coregion(Mesh& mesh, Journal* journal, FH face, double t = 0.5);

}  // namespace pam
