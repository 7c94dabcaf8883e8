// libpam/convert — the conversion's input (§4): a closed triangle mesh,
// checked (closed, oriented, manifold, finite, no degenerate or duplicate
// faces) and given the edge adjacency the level-set embedding walks.
#pragma once

#include "convert/convert_error.h"
#include "convert/scalar_field.h"
#include "mesh/build_mesh.h"
#include "mesh/progress.h"

#include <cstdint>
#include <vector>

namespace pam {

struct TriangleTopology {
  std::vector<std::uint32_t> edge_vertex;    // 2 per edge, smaller id first
  std::vector<std::uint32_t> edge_triangle;  // 2 per edge (the two faces beside it)
  std::vector<std::uint32_t> corner_edge;    // 3 per triangle: edge from corner c to c+1
  std::vector<std::uint32_t> vertex_triangle;  // one triangle holding each vertex
  std::vector<std::uint32_t> triangle_component;  // connected part of every triangle
  std::uint32_t component_count = 0;
  std::size_t n_edges() const { return edge_vertex.size() / 2; }
};

// Checks the input and builds its adjacency. Cost O(m log m) for m
// triangles. Throws ConvertError whose message lists every problem class
// with its count (diagnose_triangles): NonFinite when a coordinate is
// NaN/inf, InvalidArgument for a corner out of range, else InvalidMesh (the
// rule of the first class) for open edges, non-manifold edges or vertices,
// inconsistent orientation, repeated corners, zero-area or duplicate faces,
// unused vertices.
// Polls `ticker` (if any) between its steps.
TriangleTopology analyse_triangles(const TriangleMesh& mesh, ProgressTicker* ticker = nullptr);

// The triangles of one connected part as a mesh of their own, with the map
// from its vertex ids to the input's. O(m).
TriangleMesh extract_component(const TriangleMesh& mesh, const TriangleTopology& topology,
                               std::uint32_t component, std::vector<std::uint32_t>& vertex_map);

// Polygon arrays split into triangles, each face as a fan from its first
// corner (a quad along its 0-2 diagonal); positions copied. Preconditions:
// consistent arrays with indices in range. Throws std::invalid_argument
// naming the first face with fewer than 3 corners. O(corners).
TriangleMesh fan_triangulation(const PolygonArrays& polygons);

// A triangle mesh from polygon arrays (as read from OBJ/PLY/OFF): quads
// and convex polygons split into triangles (triangulate_polygons, which
// gives the errors and the cost); `split_faces` receives how many were split.
TriangleMesh triangles_from_polygons(const PolygonArrays& polygons, std::uint32_t* split_faces = nullptr);

}  // namespace pam
