// libpam/ops — closing an open PAM (§3.1): cap a boundary loop of rib edges
// with a polar region, a fan of triangles around a new pole.
#pragma once

#include "journal/journal.h"
#include "ops/remove_elements.h"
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

// The inverse of capping: remove pole `pole`, its spine edges and its fan,
// so its rib loop becomes a boundary loop (§6 "Branch creation or
// extension": "First, the pole is removed to create a boundary loop").
// Preconditions: `pole` is a pole (only spine edges) whose fan triangles'
// far edges are interior ribs. Changes: removes one vertex, its spines and
// its triangles (ids stay dense: moves reported); one LocalPatchStep.
// Returns a boundary half-edge of the new loop (after the renumbering).
// Cost O(valence · stars). Errors: std::invalid_argument (not a pole, a
// fan edge already on a boundary); the mesh is then unchanged.
struct UncapResult {
  HH boundary;
  Renumbering renumbering;
};
UncapResult uncap_pole(Mesh& mesh, Journal* journal, VH pole);

}  // namespace pam
