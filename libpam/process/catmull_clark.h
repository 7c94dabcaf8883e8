// libpam/process — Catmull-Clark subdivision and limit positions through
// OpenSubdiv (§5 "Subdivision", for quad-only meshes such as a PAM after
// pole quadrangulation): uniform refinement with Far::TopologyRefiner and
// Far::PrimvarRefinerReal<double>, no hand-written stencils.
#pragma once

#include "mesh/build_mesh.h"

#include <cstdint>
#include <vector>

namespace pam {

struct CatmullClarkResult {
  PolygonArrays mesh;          // the refined quads (positions: refined, not limit)
  std::vector<double> limit;   // limit-surface position of every refined vertex (3 per vertex)
};

// `levels` (1..8) uniform Catmull-Clark levels of a closed polygon mesh
// (after one level every face is a quad). Throws std::invalid_argument for
// inconsistent arrays or levels out of range. Cost O(4^levels * faces).
CatmullClarkResult catmull_clark(const PolygonArrays& mesh, int levels);

}  // namespace pam
