// libpam/convert — level-set embedding (§4 "Embedding Level Set Curves").
//
// Every edge ab with f(a) < c <= f(b) is cut at level c: the half-open
// interval ]a, b] keeps every input vertex off the curves (Figure 6), so each
// level set is a union of simple closed curves. The curves bound *bands*
// (the connected parts of the surface between consecutive levels); each band
// becomes one rib structure of the PAM: a disc holding an extremum becomes a
// pole, a cylinder a rib loop, a pair of pants (one saddle) a junction's
// theta loop (Figure 4d). The embedding reports each band's topology so the
// pipeline can insert levels where a band is anything else (a handle or two
// saddles between two slices, §8).
#pragma once

#include "convert/triangle_topology.h"

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace pam {

struct LevelBand {
  std::uint32_t index = 0;           // 0..levels: the band lies between levels index-1 and index
  int euler = 0;                     // Euler characteristic of the band
  std::vector<std::uint32_t> curves; // its boundary curves
  std::uint32_t extrema = 0;         // input vertices in it that are local extrema of f
  std::int64_t extremum = -1;        // the vertex farthest from its curves' level (discs)
  int genus() const { return (2 - euler - int(curves.size())) / 2; }
  bool is_disc() const { return curves.size() == 1 && euler == 1; }
  bool is_cylinder() const { return curves.size() == 2 && euler == 0; }
  bool is_pants() const { return curves.size() == 3 && euler == -1; }
};

struct LevelSets {
  std::vector<double> levels;              // ascending
  std::vector<std::uint32_t> vertex_band;  // band index of each input vertex
  // Cut points: one per (edge, level) crossing.
  std::vector<Eigen::Vector3d> cut_point;
  std::vector<std::uint32_t> cut_level, cut_next, cut_triangle, cut_curve;
  // cut_next follows the curve with the higher side (f >= c) on its left;
  // cut_triangle is the triangle holding the segment from a cut to its next.
  // Curves: closed polylines of cut points.
  std::vector<std::uint32_t> curve_first, curve_level, curve_size;
  std::vector<std::uint32_t> curve_below, curve_above;  // band components on each side
  std::vector<LevelBand> bands;                         // band components
  // The pieces (triangle, band) behind the band components: triangle t holds
  // bands triangle_low[t] .. triangle_low[t] + (piece_base[t+1] - piece_base[t]) - 1.
  std::vector<std::uint32_t> piece_base, triangle_low, piece_band;
  // Cut points of edge e at levels low..high-1 are edge_cut_base[e] + (level - low).
  std::vector<std::uint32_t> edge_cut_base;
};

// Embed the levels (ascending, strictly increasing) of f in the mesh.
// Cost O(m log m + cuts) for m triangles; memory O(m + cuts). f must be
// finite (checked by the caller).
LevelSets embed_level_sets(const TriangleMesh& mesh, const TriangleTopology& topology,
                           const Eigen::VectorXd& f, std::vector<double> levels);

}  // namespace pam
