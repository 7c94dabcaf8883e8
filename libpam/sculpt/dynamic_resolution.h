// libpam/sculpt — dynamic resolution after a §6 gesture (the paper's §1
// promise of a mesh that "stays evenly sampled"): where a pose or brush
// stretched spine or rib edges beyond a target length, refine the regions or
// co-regions there (§3.1, Figure 5), and where smoothing or shrinking made
// them too short, contract them — keeping a valid PAM, recorded as one
// journal step.
#pragma once

#include "journal/journal.h"
#include "mesh/mesh.h"

#include <cstdint>
#include <span>
#include <string>
#include <utility>
#include <vector>

namespace pam {

struct ResolutionOptions {
  // Spine or rib edges longer than this get refined; 0: off (the call does
  // nothing, whatever min_length says).
  double target_length = 0;
  // A region whose spine edges are ALL shorter than this (every one of them,
  // around the whole ring or fan), or a co-region whose rib edges are all
  // shorter (along the whole chain or ring), is contracted; 0: no
  // contraction. "All" rather than the mean so refinement never makes what
  // it refined contractible: a new vertex lies on its edge's perpendicular
  // bisector, so both halves of an edge longer than target_length are
  // longer than target_length / 2 > min_length, and each of the two new
  // regions (co-regions) holds one. Refinement and contraction cannot fight.
  double min_length = 0;
  // Bound on refinement rounds. A round refines the region or co-region of
  // each too-long edge found at its start (skipping those an earlier
  // refinement of the round already brought under the target); the next
  // round checks the new vertices' edges. Each round at least halves every
  // too-long edge. Reaching the bound is not an error: the report says
  // converged = false. 0 refines nothing (contraction alone).
  std::uint32_t max_rounds = 16;
};

struct ResolutionReport {
  std::uint32_t refined_regions = 0, refined_coregions = 0, contracted_regions = 0,
                contracted_coregions = 0;
  // Vertices with ids >= first_new_vertex were created by the call (all
  // after any contraction, so they are the last new_vertices ids).
  std::uint32_t first_new_vertex = 0, new_vertices = 0;
  // True when a contraction took place: vertex ids listed below moved, and
  // edge and face ids may have changed too (callers holding those re-read
  // the mesh). Refinement alone only appends, so it never renumbers.
  bool renumbered = false;
  // Vertices of the mesh as it was at the call: those a contraction removed
  // (ascending), and (id at the call, id now) for those that moved.
  std::vector<std::uint32_t> removed_vertices;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> moved_vertices;
  // False when an edge of the area is still longer than target_length
  // afterwards: max_rounds was reached, or the operation refused the region
  // or co-region (not a closed ring, fan or chain, e.g. at a junction). The
  // mesh is still a valid PAM; what could be refined was.
  bool converged = true;
  std::uint32_t rounds = 0;  // refinement rounds run
};

// Resample the part of `mesh` a gesture changed. `area` holds vertex ids
// (a gesture's affected(); repeats allowed); the edges "in the area" are
// the spine and rib edges with an endpoint in it, and a vertex created on
// such an edge joins it.
// 1. Contraction (min_length > 0): a region with a short spine edge in the
//    area whose spine edges are all shorter than min_length is contracted
//    (contract_region), a co-region with a short rib edge likewise
//    (contract_coregion). What those operations refuse (a polar region's
//    last ring, a pole left with fewer than three spines, anything that
//    would break Definition 1) is skipped, and so is a contraction that
//    would leave an edge at the merged vertices longer than target_length
//    (and longer than the longest one there before): it is undone at once.
//    The merged vertices join the area.
// 2. Refinement, in rounds: every spine edge in the area longer than
//    target_length has its region refined (refine_region at t = 0.5: a new
//    rib loop halving every spine edge of the region, also outside the
//    area), every such rib edge its co-region (refine_coregion at 0.5,
//    splitting every rib of the chain or ring). A round takes the too-long
//    edges found at its start, skipping those an earlier refinement of the
//    round already brought under the target; the next round looks at the
//    new vertices' edges only, until none is too long or max_rounds rounds
//    have run.
//    A new vertex is placed on the perpendicular bisector of its edge: the
//    midpoint moved by the mean of two arc offsets, each to the midpoint of
//    the arc of the circle through the edge and the vertex continuing it on
//    one side (along the spine or rib, straightest neighbour; across a pole
//    the opposite spine), capped at a quarter of the edge. Rib loops and
//    caps stay round whatever the spacing (exact on a circle), a straight
//    spine gets its midpoint, and it costs a few neighbour look-ups.
// Preconditions: `mesh` is a labelled PAM (not checked: that is an O(mesh)
// pass); the ids index its vertices.
// Changes: appends vertices, edges and faces; contraction removes some and
// keeps ids dense (reported). Everything is recorded in `journal` as one
// step (a group holding each operation's step) when it is not null and
// something changed; with a group open around the call (a gesture's end) it
// joins that group, which then undoes and redoes bit-exactly.
// Cost: O(area · valence + new elements + the stars of the contracted and
// refined regions and co-regions); no pass over the whole mesh, no
// mesh-sized allocation. Refining a co-region costs its length (pole to
// pole), as the operation does.
// Errors: std::invalid_argument (an option NaN, infinite or negative, or
// min_length >= target_length / 2 with both set), OutOfRangeError (an id
// in `area` not a vertex), both before any change; an unexpected failure of
// an operation (std::logic_error) rolls back everything the call did and
// rethrows. Refusals are not errors (see `converged`).
ResolutionReport resample_gesture_area(Mesh& mesh, Journal* journal,
                                       std::span<const std::uint32_t> area,
                                       const ResolutionOptions& options);

// The argument checks of resample_gesture_area alone (same errors), for
// callers that must reject bad input before committing anything. O(area).
void check_resolution_input(const Mesh& mesh, std::span<const std::uint32_t> area,
                            const ResolutionOptions& options);

// Convenience for C++ callers: g.end(journal) and the resampling of
// g.affected() land in `journal` as ONE step named `name` (a group; inside
// an open group of the caller, one member of it).
// Preconditions: g is active on `mesh`. `Gesture` is any type with
// end(Journal&) and affected() (PoseGesture, BrushGesture); end must record
// every change it commits in the journal it is given.
// Changes: what end and resample_gesture_area change. Bad options or ids
// throw before end is called (the gesture stays active). On any later throw
// nothing is added to `journal` and the mesh is exactly as it was before
// end (the gesture's last positions, same connectivity and ids); then the
// exception is rethrown. The steps are gathered in a scratch journal and
// moved into `journal` only once everything succeeded, which is what lets a
// failure keep the posed positions: cancelling a group around end would
// swap the pose back to the positions at the gesture's begin.
// Cost: end plus resample_gesture_area plus O(steps) to move them.
// Errors: those of check_resolution_input, end and resample_gesture_area.
template <class Gesture>
ResolutionReport end_with_resolution(Gesture& g, Mesh& mesh, Journal& journal,
                                     const ResolutionOptions& options, std::string name) {
  const std::span<const std::uint32_t> affected = g.affected();
  const std::vector<std::uint32_t> area(affected.begin(), affected.end());
  check_resolution_input(mesh, area, options);
  Journal scratch;
  scratch.set_budget(SIZE_MAX);
  // A throw from end or from the resampling (which rolls its own changes
  // back) leaves the scratch steps dropped, not undone: the mesh keeps the
  // positions end committed.
  g.end(scratch);
  const std::size_t end_steps = scratch.undo_count();
  const ResolutionReport report = resample_gesture_area(mesh, &scratch, area, options);
  try {
    journal.absorb(std::move(scratch), std::move(name));
  } catch (...) {
    while (scratch.undo_count() > end_steps) scratch.undo(mesh);
    throw;
  }
  return report;
}

}  // namespace pam
