// libpam/process — pole quadrangulation (§5 "Pole Quadrangulation",
// Figure 10): for export to tools that dislike high-valence vertices, every
// pole's triangle fan is rebuilt from quads around a short chain of new
// vertices, leaving at most two triangles per pole; one Catmull-Clark step
// (process/catmull_clark.h) afterwards gives a mesh with no triangles.
//
// Per pole of valence k = n + 2 (k >= 5): the shortest spoke divides the fan;
// the ceil(n/2) spokes after it counter-clockwise and the floor(n/2) before it
// form two clusters, the spoke between them belongs to neither. A cluster of
// m >= 2 spokes is split at its midpoints and the midpoints are collapsed
// into one new vertex: the two outer triangles become quads and the inner
// ones a fan of m - 1 triangles around the new vertex, whose cluster is the
// m - 2 inner spokes; this repeats until one spoke is left (it is removed and
// its two triangles become a quad) or none (a triangle stays). Poles of
// valence 3 and 4 are kept as they are: their fans are not high-valence, and
// the rule would leave the pole with valence 2.
#pragma once

#include "mesh/build_mesh.h"
#include "mesh/mesh.h"

namespace pam {

// The quadrangulated polygon mesh of a labelled PAM. Vertices keep their ids
// and positions; new vertices follow, placed by smoothing inside each fan
// (uniform Laplacian over the new vertices only, the pole and the ring
// fixed) and then put back on the fan's triangles (closest point), so the
// silhouette of the tip is kept. Faces that touch no pole are copied in
// order; the faces replacing each fan follow. The mesh is unchanged.
// Precondition: `pam` labelled (structure() valid); throws std::logic_error
// otherwise. Cost O(V + F + sum over poles of k * smoothing iterations).
PolygonArrays quadrangulate_poles(const Mesh& pam);

}  // namespace pam
