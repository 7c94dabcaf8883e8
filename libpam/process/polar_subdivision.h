// libpam/process — polar subdivision (§5 "Subdivision"): Catmull-Clark on
// the annular regions while every pole keeps its fan, its valence doubled.
//
// Topology, in the two passes of the paper: every rib edge is split (a quad
// joins its two new rib midpoints, a fan triangle joins its midpoint to the
// pole), then every spine edge, including the new ones (every face joins its
// spine midpoints). A quad becomes four quads; a fan triangle becomes two
// triangles at the pole and two quads. The line skeleton of the result is
// the subdivided skeleton: each rib loop stays a node and a new loop appears
// inside every region.
// Geometry, from the linearly refined positions: the factored Catmull-Clark
// average (1 - 3/n) v + (1/n^2) sum over faces of their other corners
// (junction vertices included); poles move halfway to their ring's mean, and
// each ring is filtered to keep its mean and first harmonic, halve the
// second and drop the rest (a circulant filter over the ring).
#pragma once

#include "mesh/mesh.h"
#include "mesh/progress.h"

namespace pam {

// One level of polar subdivision of a valid, closed PAM. Returns a new,
// labelled and validated PAM (ids: original vertices keep theirs, then one
// vertex per original edge in edge order, then new face vertices). The
// input is unchanged. Throws std::invalid_argument if the mesh is not a
// labelled PAM (validate first). With a ticker, polls it through the work
// (it throws CancelledError to cancel). Cost O(n).
Mesh polar_subdivide(const Mesh& pam, ProgressTicker* ticker = nullptr);

}  // namespace pam
