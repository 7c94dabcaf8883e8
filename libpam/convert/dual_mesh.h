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
// `place`, if given (one flag per rib vertex, front.rib_pole.size()), limits
// the placement to the flagged rib vertices; the others keep position 0
// and the faces are all there. The error-driven refit checks only the part
// of the PAM near its new levels, and placing the rest is most of a dual's
// time; place_rib_vertices completes such a dual once it is kept.
PolygonArrays dual_mesh(const TriangleMesh& mesh, const Eigen::VectorXd& f, const TriangleIndex& surface,
                        const Front& front, ProgressTicker* ticker = nullptr,
                        const std::vector<bool>* place = nullptr);

// Places the rib vertices of `polygons` (from dual_mesh with `place`) that
// were left out, as dual_mesh would have: afterwards the polygons equal
// those of a dual_mesh call without `place`, bit for bit. O(rib vertices left out).
void place_rib_vertices(const TriangleMesh& mesh, const Eigen::VectorXd& f, const TriangleIndex& surface,
                        const Front& front, const std::vector<bool>& placed, PolygonArrays& polygons,
                        ProgressTicker* ticker = nullptr);

}  // namespace pam
