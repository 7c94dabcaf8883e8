// libpam/ops — removing a PAM feature (§3.1, Figure 5c, the inverse of
// attaching one): cut at a rib loop, delete everything on one side, cap the
// hole with a polar region.
#pragma once

#include "journal/journal.h"
#include "mesh/mesh.h"
#include "ops/remove_elements.h"

namespace pam {

struct RemoveFeatureResult {
  VH pole;                  // the cap's new pole
  std::size_t removed_faces = 0;
  Renumbering renumbering;  // elements moved into freed ids by the deletion
};

// Remove the side of the rib loop through rib half-edge `rib` on which
// face(rib) lies, and cap the kept side with a fan whose pole sits at the
// loop's centroid. When the loop is part of a junction (Figure 4d), the cut
// follows the ring of face(rib)'s region along the junction loop, and the
// hole is stitched shut along its two arcs between the two junction
// vertices (they must have equal length), so the two remaining branches
// join; `pole` is then invalid. Preconditions: a labelled closed PAM whose
// cut separates the model.
// Changes: deletes the removed side (ids stay dense: moves reported), adds
// a pole and a fan; one journal step. Cost O(removed side + loop).
// Errors: std::invalid_argument (not a rib half-edge), std::domain_error
// (the cut does not separate the model, or a junction hole whose arcs
// differ in length or that has other than two junction vertices); the mesh
// is then unchanged.
RemoveFeatureResult remove_feature(Mesh& mesh, Journal* journal, HH rib);

}  // namespace pam
