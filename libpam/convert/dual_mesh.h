// libpam/convert — the dual (§4 "Obtaining a Polar Annular Mesh"): every
// curve sample (a pre-dual vertex of valence four, or three at an extremum)
// becomes a quad (or a fan triangle), every pre-dual face a PAM vertex. Each
// curve turns into one ring of quads or one fan; each band into one rib loop,
// a junction's theta loop, or a pole.
#pragma once

#include "convert/front_propagation.h"
#include "convert/surface_distance.h"
#include "mesh/build_mesh.h"
#include "mesh/progress.h"

namespace pam {

// The PAM polygons of a planned front. A rib vertex sits at the centroid of
// its pre-dual face's samples, moved to the closest point of the input
// surface (`surface` indexes `mesh`), so the PAM lies on the input, and from
// there along the surface into its band (where the field f, the one the
// levels were embedded in, lies between the band's levels); a pole sits on
// the extremum of its disc. O(samples). Throws ConvertError(Failed) if a face
// would be degenerate. Polls `ticker` (if any) as it goes.
PolygonArrays dual_mesh(const TriangleMesh& mesh, const Eigen::VectorXd& f, const TriangleIndex& surface,
                        const Front& front, ProgressTicker* ticker = nullptr);

}  // namespace pam
