// libpam/convert — vertices no face uses, dropped from the conversion's
// input (§4 slices faces; a lone vertex has no level curve), with the map
// back to the caller's ids so constraints and given fields still apply.
#pragma once

#include "mesh/triangle_mesh.h"

#include <cstdint>
#include <vector>

namespace pam {

struct CompactedTriangles {
  TriangleMesh mesh;                        // the used vertices only, in their input order
  std::vector<std::uint32_t> input_vertex;  // mesh vertex -> input vertex id
  std::vector<std::int64_t> mesh_vertex;    // input vertex -> mesh vertex id, -1 if unused
  std::uint32_t dropped = 0;                // input vertices in no face
};

// `mesh` without the vertices no triangle uses; triangles re-indexed, in
// their order. Preconditions: none (a corner out of range is copied as it
// is, for the input check to name). Changes nothing in `mesh`. Cost O(n + m). When nothing is
// unused the mesh is copied and the maps are the identity.
CompactedTriangles drop_unused_vertices(const TriangleMesh& mesh);

}  // namespace pam
