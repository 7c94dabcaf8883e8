// libpam/sculpt — branch creation and extension (§6 "Branch creation or
// extension"): an incision around the picked vertex, a swept tube along the
// stroke's skeletal curve, stitched into the opening; on a pole the pole is
// removed and the branch continued from its rib loop.
#pragma once

#include "journal/journal.h"
#include "mesh/mesh.h"
#include "sculpt/camera.h"
#include "sculpt/mirror_plane.h"
#include "sculpt/pick_index.h"

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

namespace pam {

struct BranchOptions {
  // Touch form: the branch width w is width_fraction of the perimeter of the
  // picked vertex's rib loop when the stroke moves at reference_speed
  // (pixels per second), proportional to the speed otherwise (§6), and
  // clamped to [min_fraction, max_fraction] of the perimeter.
  double width_fraction = 0.25;
  double reference_speed = 800;
  double min_fraction = 0.1, max_fraction = 0.45;
  // The curve's tangent at v turns from the surface normal to the stroke
  // over this fraction of its arc length (§6: "say 1/3").
  double normal_falloff = 1.0 / 3.0;
  // Distance between the new rib loops; 0: as long as the new rib edges.
  double loop_spacing = 0;
  // Round the tip: the last loops shrink onto the pole like a hemisphere.
  bool round_tip = true;
  // Pick radius of the touch form, pixels.
  double pick_pixels = 40;
  std::optional<MirrorPlane> mirror;  // also build the mirrored branch
};

struct BranchResult {
  // The branch's vertices (and, with a mirror, the mirrored branch's) are
  // [first_vertex, first_vertex + vertex_count); the poles are listed.
  std::uint32_t first_vertex = 0, vertex_count = 0;
  std::vector<std::uint32_t> poles;
  // Vertices that existed before and moved (the opening around v).
  std::vector<std::uint32_t> moved_vertices;
  // Existing vertices whose id changed (old, new): extending removes the
  // pole, and the last vertex takes its id.
  std::vector<std::pair<std::uint32_t, std::uint32_t>> renumbered;
  std::uint32_t vertex = 0;  // the vertex (or pole, when extending) it grew from
  bool extended = false;     // grew from a pole
  bool mirrored = false;     // the mirrored branch was built too
};

// 3D form: grow a branch of width `width` at non-pole vertex v along
// `curve` (model-space points; the first is moved onto v), whose tangent at
// v is turned onto the surface normal there with a smooth fall-off (§6).
// Preconditions: a closed, labelled PAM; v on a simple rib loop (no
// junction). Changes: an incision around v opened into a hole, a tube with
// one pole stitched into it; one journal step. Ids of existing vertices are
// kept. Cost O(new + loop). Errors (the mesh is then unchanged):
// std::invalid_argument (v a pole or out of range, a width not positive or
// wider than the loop, a curve of < 2 points or zero length),
// NonFiniteError; std::domain_error from the underlying operations.
BranchResult create_branch(Mesh& mesh, Journal* journal, VH v, std::span<const OpenMesh::Vec3d> curve,
                           double width, const BranchOptions& options = {});

// 3D form at a pole: remove the pole and continue its branch along `curve`
// (first point moved onto the centre of the pole's rib loop) with the
// loop's radius and vertex count. Errors as create_branch (not a pole).
BranchResult extend_branch(Mesh& mesh, Journal* journal, VH pole, std::span<const OpenMesh::Vec3d> curve,
                           const BranchOptions& options = {});

// Touch form: the first sample picks a visible vertex (or, when a pole is
// nearer on screen, the pole: extend), the stroke lies on the view plane
// through it, the width follows the stroke's speed. `index` must be synced.
// Errors as above, and std::invalid_argument when the stroke misses the
// model (no visible vertex within options.pick_pixels).
BranchResult branch_from_stroke(Mesh& mesh, Journal* journal, const PickIndex& index, const Camera& camera,
                                std::span<const TouchSample> stroke, const BranchOptions& options = {});

}  // namespace pam
