// libpam/ops — contracting a co-region (§3.1, Figure 5b, the inverse of
// co-region refinement): collapse every rib edge of the co-region, each pair
// of vertices merged at its midpoint, so the spine edges on its two sides
// become one.
#pragma once

#include "journal/journal.h"
#include "mesh/mesh.h"
#include "ops/contract_region.h"

namespace pam {

// Contract the co-region containing `face` (a chain from fan triangle to fan
// triangle, a ring of quads, or on an open PAM a chain from a fan to a
// boundary loop, which then loses one edge). Each rib keeps its first vertex (in walk
// order) at the pair's midpoint; poles at the chain's ends lose one spine.
// Preconditions: a labelled PAM.
// Changes: removes the co-region's faces, its rib edges, one spine per face
// and one vertex per rib; ids stay dense (moves reported); one journal step.
// Cost: O(co-region + stars of its vertices).
// Errors: std::invalid_argument (bad face); std::domain_error naming what
// the result would break (a pole with fewer than 3 spines, a rib loop of
// fewer than 3 vertices, a double edge, a co-region touching itself); the
// mesh is then unchanged.
ContractResult contract_coregion(Mesh& mesh, Journal* journal, FH face);

}  // namespace pam
