// libpam/ops — closing an open PAM (§3.1): cap a boundary loop of rib edges
// with a polar region, a fan of triangles around a new pole.
#pragma once

#include "journal/journal.h"
#include "mesh/mesh.h"

#include <optional>

namespace pam {

// Cap the boundary loop containing boundary half-edge `boundary` with a fan
// around a new pole at `pole` (default: the loop's centroid).
// Preconditions: `boundary` is a boundary half-edge whose loop has at least 3
// edges, all ribs; `pole` finite. Changes: appends one vertex, one spine edge
// per loop vertex and one triangle per loop edge; one LocalPatchStep.
// Returns the pole. Cost O(loop + stars of its vertices).
// Errors: std::invalid_argument (not a boundary half-edge, loop too short,
// a spine on the loop, non-finite point); the mesh is then unchanged.
VH cap_boundary(Mesh& mesh, Journal* journal, HH boundary,
                std::optional<OpenMesh::Vec3d> pole = std::nullopt);

}  // namespace pam
