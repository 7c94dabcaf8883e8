// libpam/convert — the marching front (§4 "Separating Vertices and
// Collapsing Edges", Figure 7): how many vertices each level curve carries
// and where they sit, so that after the dual every curve is one ring of quads
// (or a fan at an extremum) and every band one rib loop (or a junction).
//
// The paper reaches this state by editing the sliced mesh: it separates each
// curve from the one inside it, collapses the edges that form triangles with
// it, and removes valence-5 vertices at saddles afterwards. The outcome is
// fixed by topology: along a chain of cylinders every curve has the count of
// its inner neighbour (the front carries it outward), a saddle splits one
// count into two arcs, and each vertex has one edge to each neighbouring
// curve. pamesh computes that outcome directly on the traced curves, so
// none of the prototype's failure modes (failed collapses, valence-3
// non-poles, annealed flips) can occur:
//  * counts: one per chain of cylinders (a Reeb-graph arc), from the local
//    perimeter and the target edge length when sampling is adaptive (§8:
//    thin parts keep their branches, fat parts are not oversampled), and
//    made consistent at each saddle (n_X + n_Y + n_Z even, each below the
//    sum of the others);
//  * placement: samples at even arc-length spacing on each curve (the
//    paper's smoothing in the parameter domain, without shrinkage), phased
//    so neighbouring curves line up (the flips' shortest edges), and split
//    at each saddle where the three curves come closest (the junctions).
#pragma once

#include "convert/level_set_embedding.h"

#include <cstdint>
#include <vector>

namespace pam {

struct FrontOptions {
  double target_edge = 0;       // > 0: wanted edge length along the curves
  bool adaptive = true;         // per-branch counts (false: one count everywhere)
};

struct CurveGap {
  std::uint32_t curve, gap;  // gap g of a curve lies between its samples g-1 and g
};

struct Front {
  std::vector<std::uint32_t> count;  // samples per curve
  // Samples of each curve in curve order: positions and the input triangle
  // holding each (for projection), concatenated; curve c starts at sample_base[c].
  std::vector<std::uint32_t> sample_base;
  std::vector<Eigen::Vector3d> sample_point;
  std::vector<std::uint32_t> sample_triangle;
  // Rib vertices of the PAM (faces of the pre-dual mesh): a pole (input
  // vertex) or the curve gaps the vertex closes.
  std::vector<std::int64_t> rib_pole;
  std::vector<std::uint32_t> rib_begin;  // offsets into rib_gaps (size ribs+1)
  std::vector<CurveGap> rib_gaps;
  // The range of the field over each rib vertex's band: the lowest and
  // highest level of its curves.
  std::vector<double> rib_low, rib_high;
  // Rib vertex at gap g of curve c on its lower (0) / upper (1) side:
  // gap_vertex[side][sample_base[c] + g].
  std::vector<std::uint32_t> gap_vertex[2];
};

// Plan the front on embedded level sets whose bands are all discs,
// cylinders or pants (the pipeline refines levels until they are) and
// whose curves have a non-disc band on at least one side. Cost
// O(cuts + samples + pants * curve^2). Throws ConvertError(Failed) when the
// counts cannot be made consistent.
Front propagate_front(const LevelSets& levels, const FrontOptions& options);

}  // namespace pam
