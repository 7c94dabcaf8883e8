// libpam/mesh — computing the derived structure of §3 (poles, regions,
// co-regions, rib loops and the line skeleton) from connectivity and labels.
#pragma once

#include "mesh/mesh.h"

namespace pam {

// Requires every edge labelled (a validated PAM gives meaningful results;
// other labelled meshes give well-defined but unspecified groupings).
// Cost O(V + E + F) with union-find.
Structure compute_structure(const Mesh& mesh);

}  // namespace pam
