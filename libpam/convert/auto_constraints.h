// libpam/convert — automatic constraints for the harmonic field (§8 leaves
// "automatic generation of f to future work"; §4 places constraints "on
// the tips of protrusions").
//
// Protrusion tips are the persistent maxima of the geodesic distance from
// one extremity: start anywhere, take the farthest vertex r (the end of a
// longest path, itself a tip), and keep every local maximum of the
// distance from r whose peak rises at least `persistence` times the
// largest distance above the saddle where it merges with a higher one
// (0-dimensional persistence of the superlevel sets). r gets 0, the tips 1,
// so f rises from one protrusion into all others and each tip becomes a
// pole.
#pragma once

#include "convert/scalar_field.h"
#include "convert/triangle_topology.h"
#include "mesh/progress.h"

#include <cstdint>
#include <vector>

namespace pam {

struct AutoConstraintOptions {
  double persistence = 0.06;  // fraction of the longest geodesic distance
};

struct Protrusions {
  std::vector<std::uint32_t> roots;  // one per connected part (value 0)
  std::vector<std::uint32_t> tips;   // all parts (value 1)
};

// Find the protrusions of every connected part. Cost O(n log n)
// (two Dijkstra runs on the edge graph per part). Polls `ticker` (if any)
// between its steps.
Protrusions find_protrusions(const TriangleMesh& mesh, const TriangleTopology& topology,
                             const AutoConstraintOptions& options = {}, ProgressTicker* ticker = nullptr);

// The constraints of the automatic mode: roots 0, tips 1.
FieldConstraints automatic_constraints(const Protrusions& protrusions);

}  // namespace pam
