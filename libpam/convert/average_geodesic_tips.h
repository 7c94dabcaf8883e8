// libpam/convert — protrusion tips as the persistent, slender maxima of an
// average geodesic distance plus a distance from the centre (§4 places the
// harmonic field's constraints "on the tips of protrusions"; §8 leaves their
// automatic choice to future work).
//
// The distance from a single extremity has no maximum on a protrusion that
// points back towards that extremity or sideways from it (a nose seen from
// the neck, ears seen from a foot). The mean of the geodesic distances from
// k sources spread by farthest-point sampling rises towards every
// protrusion from every side, by about the protrusion's length, so each tip
// is a maximum of it. It hardly rises towards the blunt ends of a body that
// lie geodesically near its middle (a rump, the corner of a seat, a stub of
// a tail, a head sitting between its shoulders), which the Euclidean
// distance from the part's area centroid does rise towards; the field is
// the sum, the centroid distance weighted by `centroid_weight` (a
// protrusion of length l raises the sum by about (1 + centroid_weight / 2) l:
// the centroid distance by l cos(angle to the radial direction), 1/2 on
// average over the outward directions; that factor turns the field's
// persistence back into a length). A maximum is kept when
//  - its 0-dimensional persistence (peak minus the saddle where its
//    superlevel component merges with a higher one), as a length, is at
//    least `smallest_protrusion` times the bounding-box diagonal (the scale:
//    the shortest protrusion kept), and
//  - the component is slender: length^2 / area >= `slenderness` (a finger
//    or a leg: 0.3 and more; a wide ear, a snout or a head: 0.02 to 0.1; a
//    flat bump of the same height: below 0.02),
// and it is then moved to the area centre of its top cap (the vertices
// within a tenth of its persistence of the peak, at most 3 % of the
// diagonal; 1 % for the part's highest maximum), so a flat sole or a rounded head gets its tip in
// the middle instead of on a rim. Tips closer than `merge_distance` diagonals to a more persistent
// one are dropped.
#pragma once

#include "convert/triangle_topology.h"
#include "mesh/progress.h"

#include <cstdint>
#include <vector>

namespace pam {

struct AverageGeodesicTipOptions {
  std::uint32_t sources = 8;           // farthest-point sources of the average (1..64)
  double smallest_protrusion = 0.018;  // shortest protrusion kept, fraction of the diagonal
  double slenderness = 0.015;          // length^2 / area of the protrusion, at least
  double merge_distance = 0.03;        // fraction of the diagonal
  double centroid_weight = 0.4;        // of the distance from the part's centroid (0: none)
};

struct AverageGeodesicTips {
  // Per connected part: its tips, most persistent first (so front() is the
  // part's highest maximum), as vertex ids of `mesh`.
  std::vector<std::vector<std::uint32_t>> parts;
};

// The protrusion tips of every connected part of `mesh` (analysed as
// `topology`). Preconditions: options in range (sources 1..64, the other
// four finite and >= 0), else std::invalid_argument and nothing is
// computed. Changes nothing. Cost O(k n log n) for k sources (k + 1
// Dijkstra runs on the edge graph per part and one sort). Every part gets at
// least one tip (its highest maximum). Polls `ticker` (if any) after each
// Dijkstra run.
AverageGeodesicTips find_average_geodesic_tips(const TriangleMesh& mesh,
                                               const TriangleTopology& topology,
                                               const AverageGeodesicTipOptions& options = {},
                                               ProgressTicker* ticker = nullptr);

}  // namespace pam
