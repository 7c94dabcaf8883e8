// libpam/ops — contracting a region (§3.1, Figure 5a, the inverse of
// refinement): collapse every spine edge of the region, so its two rib loops
// become one (an annular region) or its rib loop becomes the pole (a polar
// region). Preferred for simplification because it averages (§3.1, §5).
#pragma once

#include "journal/journal.h"
#include "mesh/mesh.h"
#include "ops/remove_elements.h"

namespace pam {

struct ContractResult {
  Renumbering renumbering;  // elements moved into freed ids
};

// Contract the region containing `face`.
// Annular: each spine edge's two vertices merge at their midpoint (the
// vertex on the side holding the region's smallest vertex id keeps its id).
// Polar: the rib loop and the pole merge into the pole, placed at the
// midpoint of the pole and the loop's barycentre; the neighbouring ring
// becomes the new fan.
// Preconditions: a labelled PAM.
// Changes: removes the region's faces, its spine edges, one side's rib
// edges and vertices; ids stay dense by moving last elements into the freed
// slots (reported in the result); one LocalPatchStep.
// Cost: O(region + stars of its vertices), independent of the mesh size.
// Errors: std::invalid_argument (bad face); std::domain_error naming the
// rule the result would break (the region's sides are one loop, a vertex
// would gain a double edge, the neighbour of a fan is not a ring of quads,
// the fan's loop is part of a junction); the mesh is then unchanged.
ContractResult contract_region(Mesh& mesh, Journal* journal, FH face);

}  // namespace pam
