// libpam/sculpt — branch deletion (§6 "Branch cut-copy-and-paste": "A long
// swipe across the branch then deletes it. If the pin point lies at a rib
// junction, we close the hole by stitching boundary edges together.
// Otherwise, a polar region is used to close the rib loop").
#pragma once

#include "journal/journal.h"
#include "mesh/mesh.h"
#include "sculpt/camera.h"
#include "sculpt/mirror_plane.h"
#include "sculpt/pick_index.h"

#include <cstdint>
#include <optional>
#include <span>
#include <utility>
#include <vector>

namespace pam {

struct DeleteResult {
  std::size_t removed_vertices = 0, removed_faces = 0;
  // The caps' new poles (none where a junction was stitched shut).
  std::vector<std::uint32_t> poles;
  // Surviving vertices whose id changed (old, new): ids stay dense.
  std::vector<std::pair<std::uint32_t, std::uint32_t>> renumbered;
  bool mirrored = false;
};

// 3D form: delete the branch beyond the rib loop through `pin` on the side
// of `side` (or the smaller side), and close the hole. With `mirror`, the
// branch at the pin's reflection (the nearest non-pole vertex to it) goes
// too, in the same step. Errors as branch_side and remove_feature; the
// mesh is then unchanged. Cost O(removed + loop). One journal step.
DeleteResult delete_branch(Mesh& mesh, Journal* journal, VH pin, const std::optional<OpenMesh::Vec3d>& side,
                           const std::optional<MirrorPlane>& mirror = std::nullopt);

// Touch form: the pin is the visible vertex nearest `pin` on screen, the
// side the surface under the swipe's samples (their mean hit point; the
// smaller side when the swipe misses the model). Throws
// std::invalid_argument when the pin misses the model.
DeleteResult delete_branch_at(Mesh& mesh, Journal* journal, const PickIndex& index, const Camera& camera,
                              const TouchSample& pin, std::span<const TouchSample> swipe, double pick_pixels,
                              const std::optional<MirrorPlane>& mirror = std::nullopt);

}  // namespace pam
