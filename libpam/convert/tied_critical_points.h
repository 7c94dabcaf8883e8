// libpam/convert — critical points at one value, pulled apart (§4 needs
// every band between two levels to be a disc, a cylinder or a pair of
// pants, so no two critical points may share a level interval). A height
// field on a symmetric model puts its two armpit saddles at the same height
// to the last bit; distinct_values breaks the tie by far less than any level
// can resolve, and the band between them keeps four boundary curves however
// finely it is sliced ("a degenerate critical point").
#pragma once

#include "convert/level_set_embedding.h"
#include "convert/triangle_topology.h"

#include <Eigen/Core>

#include <cstdint>

namespace pam {

// Part the critical points in level interval `interval` of `ls` (the
// vertices with ls.vertex_band == interval: on a failing, vanishingly thin
// interval, the ones no level separates), changing f near them only:
//  * two or more vertices: their values are spread over a quarter of the
//    smallest gap between any of them and a neighbour outside the set, in
//    the order of their values; no vertex passes a neighbour outside the
//    set, so no critical point appears or vanishes, and a level fits
//    between them afterwards;
//  * one vertex whose link runs above and below it 2k >= 6 times (a saddle
//    of multiplicity k - 1 at one vertex, a monkey saddle): the shortest run
//    of its link is moved just across f(v) (by less than half the gap to any
//    other value around), which joins its two neighbouring runs and leaves
//    saddles of lower multiplicity at distinct values.
// Returns false (f unchanged) otherwise (one vertex that is no multiple
// saddle, or a zero gap). Preconditions: `ls` embeds f on `mesh`,
// `topology` is its adjacency. Cost O(n + edges). No errors.
bool separate_tied_vertices(const TriangleMesh& mesh, const TriangleTopology& topology,
                            Eigen::VectorXd& f, const LevelSets& ls, std::uint32_t interval);

}  // namespace pam
