// libpam/ops — taking a connected piece out of a mesh (§3.1: after cutting a
// whole rib loop the model is in two pieces; either can be kept).
#pragma once

#include "journal/journal.h"
#include "mesh/mesh.h"
#include "ops/remove_elements.h"

namespace pam {

struct SplitResult {
  Mesh piece;               // the component, ids renumbered in its own order
  Renumbering renumbering;  // moves in the remaining mesh
};

// Move the connected component containing `face` into a new mesh (labels
// kept; it may be open) and delete it from `mesh` (one journal step).
// Cost O(component + moved elements' stars). Errors: std::invalid_argument
// (bad face, or the component is the whole mesh); the mesh is then unchanged.
SplitResult split_component(Mesh& mesh, Journal* journal, FH face);

}  // namespace pam
