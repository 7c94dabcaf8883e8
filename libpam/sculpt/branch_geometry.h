// libpam/sculpt — the geometry shared by the branch tools of §6: the
// skeletal curve that leaves the surface along its normal, and a tube grown
// from a boundary loop along such a curve.
#pragma once

#include "journal/journal.h"
#include "mesh/mesh.h"
#include "sculpt/branch_create.h"

#include <span>
#include <vector>

namespace pam {

// The curve moved to start at `origin`, its segments turned so its tangent
// there is `direction`, the turn fading smoothly (smoothstep) to none at
// `falloff` of its arc length (§6: "applied with a smooth fall-off within a
// fraction (say 1/3) of the arc length"). A zero direction or falloff turns
// nothing. Throws std::invalid_argument for a zero-length curve. O(n).
std::vector<OpenMesh::Vec3d> aligned_curve(std::span<const OpenMesh::Vec3d> curve, const OpenMesh::Vec3d& origin,
                                           const OpenMesh::Vec3d& direction, double falloff);

// Grow a tube from boundary loop `hole` (rib edges) along `skeleton` (its
// first point the loop's centre): the loop's own positions are the tube's
// first loop, the next loop blends into circles of `radius`, loops are
// `options.loop_spacing` apart (0: square quads) and the tube ends in a
// pole at the curve's end (rounded when options.round_tip). The tube is
// stitched into the hole. Records on `scratch`. Returns the new pole.
// Cost O(tube + loop). Throws std::invalid_argument (curve too short).
struct GrownTube {
  std::uint32_t pole = 0;
};
GrownTube grow_tube(Mesh& mesh, Journal& scratch, HH hole, const std::vector<OpenMesh::Vec3d>& skeleton,
                    double radius, const BranchOptions& options);

// The rib path centred on walk[0]'s origin: `count` edges, or (count 0)
// about `width` long, at least 2 edges and short of the whole loop by 2.
// O(path).
std::vector<VH> rib_path_around(const Mesh& mesh, const std::vector<HH>& walk, double width, std::size_t count);

// Open an incision's slit into a hole: vertex k of its 2n-edge boundary (k
// = 0 at path.front()) moves off the slit along its spine by
// h |sin(pi k / n)|, h at most half the path's length and 45 % of the spine
// (so no face folds). Records one move step on `journal`. Returns the moved
// ids. O(path).
std::vector<std::uint32_t> open_incision(Mesh& mesh, Journal& journal, HH boundary, const std::vector<VH>& path);

// The rotation of stitch_boundaries that pairs loop `first` with loop
// `second` best (least sum of squared distances of paired vertices).
// O(n^2) for loops of n edges (n is a loop's size, small).
int best_stitch_rotation(const Mesh& mesh, HH first, HH second);

}  // namespace pam
