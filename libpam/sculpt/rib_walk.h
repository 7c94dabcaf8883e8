// libpam/sculpt — local walks along a rib loop (§3: around a non-pole vertex
// edges alternate rib and spine, so a simple rib loop is found from any of
// its vertices in O(loop), without the whole-mesh structure).
#pragma once

#include "mesh/mesh.h"

#include <vector>

namespace pam {

// The rib half-edges of the rib loop through v in walk order, the first
// leaving v (of v's two rib half-edges, the one met first around v), the
// last arriving at v. Throws std::invalid_argument naming the problem when
// v is out of range, a pole, on a boundary, or the loop meets a junction
// (a vertex with more than two rib edges, Figure 4d). O(loop).
std::vector<HH> rib_loop_walk(const Mesh& mesh, VH v);

// The vertices one spine step from each loop vertex on the side of face(h)
// of the walk's half-edges (`left`) or the other side: the next rib loop's
// vertices, or a pole repeated. O(loop).
std::vector<VH> spine_neighbours(const Mesh& mesh, const std::vector<HH>& walk, bool left);

// Sum of the lengths of the half-edges' edges. O(n).
double walk_length(const Mesh& mesh, const std::vector<HH>& walk);

// Centroid of the half-edges' origins. O(n).
OpenMesh::Vec3d walk_centroid(const Mesh& mesh, const std::vector<HH>& walk);

}  // namespace pam
