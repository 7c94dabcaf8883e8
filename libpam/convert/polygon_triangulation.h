// libpam/convert — polygon input for the conversion (§4 slices a triangle
// mesh): quads and convex polygons split into triangles on the way in, so
// the quad-dominant exports of modelling tools convert; the PAM keeps no
// trace of the split (it is built from level curves, not input faces).
#pragma once

#include "mesh/build_mesh.h"
#include "mesh/triangle_mesh.h"

#include <cstdint>

namespace pam {

// Triangles from polygon arrays: triangles copied; a quad split along the
// diagonal that leaves both halves facing the quad's (Newell) normal, the
// shorter one when both do; a convex polygon of more corners split by
// repeatedly cutting off the corner whose diagonal is shortest (no slivers
// from a long fan). Positions copied; vertex ids unchanged.
// Preconditions: none (arrays are checked). `split_faces`, if not null,
// receives the number of faces of more than 3 corners.
// Throws ConvertError(InvalidArgument) for positions not a multiple of 3,
// sizes and indices that disagree, an index out of range, a face of fewer
// than 3 corners, or a polygon of 5+ corners that is not convex in its own
// plane (naming the face). Cost O(corners) (O(k^2) for a k-gon).
TriangleMesh triangulate_polygons(const PolygonArrays& polygons,
                                  std::uint32_t* split_faces = nullptr);

}  // namespace pam
