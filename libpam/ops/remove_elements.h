// libpam/ops — deleting elements while keeping ids dense (DESIGN: "move the
// last element into a freed slot and record the move"), in O(removed).
#pragma once

#include "journal/local_patch.h"
#include "mesh/mesh.h"

#include <utility>
#include <vector>

namespace pam {

// Old id -> new id of every element that moved into a freed slot.
struct Renumbering {
  std::vector<std::pair<int, int>> vertices, edges, faces;
};

// Remove elements the caller has already unlinked: no surviving element may
// reference them. Each freed slot receives the current last element of its
// kind, whose references are rewritten; `edit` saves every record before it
// changes. Cost O(removed · star size). Throws std::logic_error on ids out of
// range.
Renumbering remove_unlinked(Mesh& mesh, LocalEdit& edit, std::vector<int> vertices,
                            std::vector<int> edges, std::vector<int> faces);

// Put each half-edge takers[i] in the place of replaced[i] in its face loop
// (next, prev, face, and the face's half-edge pointer). All places are read
// before any is written, so replaced half-edges may neighbour each other.
// The replaced half-edges are left dangling for the caller to unlink or
// reuse. O(k). The shared step of contraction, stitching and incision.
void take_places(PolyMesh& m, const std::vector<HH>& takers, const std::vector<HH>& replaced);

}  // namespace pam
