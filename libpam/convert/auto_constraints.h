// libpam/convert — automatic constraints for the harmonic field (§8 leaves
// "automatic generation of f to future work"; §4 places constraints "on
// the tips of protrusions").
//
// Two tip finders. The default, TipFinder::AverageGeodesic
// (average_geodesic_tips.h), keeps the persistent, slender maxima of the
// mean geodesic distance from spread sources plus a share of the distance
// from the part's centroid, down to protrusions of `smallest_protrusion`
// diagonals: short, wide and close-together ones (ears, snouts, toes) and
// blunt ends (a rump, a tail stub) too, and no flat bumps; the part's
// highest maximum gets 0 and the other tips 1. TipFinder::SingleExtremity is the earlier
// finder, kept for comparison (bench/bench_tips): the persistent maxima of
// the geodesic distance from one extremity: start anywhere, take the farthest vertex r (the end of
// a longest path, itself a tip), and keep every local maximum of the distance from r whose peak
// rises at least `persistence` times the largest distance above the saddle where it merges with a
// higher one (0-dimensional persistence of the superlevel sets). r gets 0, the tips 1, so f rises
// from one protrusion into all others and each tip becomes a pole.
#pragma once

#include "convert/average_geodesic_tips.h"
#include "convert/scalar_field.h"
#include "convert/triangle_topology.h"
#include "mesh/progress.h"

#include <cstdint>
#include <vector>

namespace pam {

enum class TipFinder {
  AverageGeodesic,  // default: average geodesic distance, slender persistent maxima
  SingleExtremity,  // the earlier finder: distance from one extremity, `persistence`
};

struct AutoConstraintOptions {
  TipFinder finder = TipFinder::AverageGeodesic;
  // AverageGeodesic: the shortest protrusion kept, a fraction of the
  // bounding-box diagonal (the finder's own default, 1.8 %).
  double smallest_protrusion = AverageGeodesicTipOptions{}.smallest_protrusion;
  double persistence = 0.06;  // SingleExtremity: fraction of the longest geodesic distance
};

struct Protrusions {
  std::vector<std::uint32_t> roots;  // one per connected part (value 0)
  std::vector<std::uint32_t> tips;   // all parts (value 1)
};

// Find the protrusions of every connected part with `options.finder`.
// Changes nothing. Cost O(n log n): AverageGeodesic 10 Dijkstra runs on the
// edge graph per part, SingleExtremity two. Throws std::invalid_argument
// for a negative or non-finite smallest_protrusion. Polls `ticker` (if
// any) between its steps.
Protrusions find_protrusions(const TriangleMesh& mesh, const TriangleTopology& topology,
                             const AutoConstraintOptions& options = {},
                             ProgressTicker* ticker = nullptr);

// The constraints of the automatic mode: roots 0, tips 1.
FieldConstraints automatic_constraints(const Protrusions& protrusions);

}  // namespace pam
