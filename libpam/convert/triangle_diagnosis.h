// libpam/convert — every problem of a triangle mesh at once (§4 takes a
// closed, oriented, manifold triangle mesh): counts per problem class and
// the first instance of each, so one message tells a user everything to fix.
#pragma once

#include "mesh/triangle_mesh.h"
#include "mesh/violation.h"

#include <cstdint>
#include <string>

namespace pam {

struct TriangleDiagnosis {
  std::size_t vertices = 0, triangles = 0;
  std::size_t non_finite_vertices = 0;    // a NaN or infinite coordinate
  std::size_t out_of_range_corners = 0;   // a corner index >= vertex count (or < 0)
  std::size_t open_edges = 0;             // edges with one face
  std::size_t boundary_loops = 0;         // connected chains of open edges
  std::size_t non_manifold_edges = 0;     // edges with more than two faces
  std::size_t inconsistent_edges = 0;     // two faces running the edge the same way
  std::size_t non_manifold_vertices = 0;  // several fans meeting at one vertex
  std::size_t degenerate_faces = 0;       // a repeated corner or zero area
  std::size_t duplicate_faces = 0;        // faces on the vertices of an earlier face
  std::size_t unused_vertices = 0;        // in no face
  std::size_t components = 0;             // edge-connected parts (informative, not a problem)
  // The first instance of each class (vertex, triangle or edge end ids), -1 if none.
  std::int64_t first_non_finite = -1, first_out_of_range = -1, first_degenerate = -1,
               first_unused = -1;
  std::int64_t first_open[2] = {-1, -1}, first_non_manifold_edge[2] = {-1, -1},
               first_inconsistent[2] = {-1, -1};
  std::int64_t first_non_manifold_vertex = -1, first_duplicate[2] = {-1, -1};

  // True when nothing but unused vertices (if `allow_unused`) is wrong.
  bool ok(bool allow_unused = false) const;
  // The rule of the first problem class, in the order of the members above.
  Rule rule(bool allow_unused = false) const;
  // "the triangle mesh has N problems: 223 open edges in 5 boundary loops
  // (first 3-7); 8 unused vertices (first 8)" — every class with its count
  // and first instance; "" when ok(allow_unused).
  std::string message(bool allow_unused = false) const;
};

// Diagnose `mesh`: every class above counted in one pass. Changes nothing.
// Zero area is relative: twice the area below 1e-14 diagonal² (as the
// conversion's check). Cost O(m log m) for m triangles, O(n + m) memory.
// Never throws for bad input (that is what it reports); std::bad_alloc only.
TriangleDiagnosis diagnose_triangles(const TriangleMesh& mesh);

}  // namespace pam
