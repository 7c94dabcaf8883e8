// libpam/process — refitting a PAM to its source triangle mesh (§5,
// Figure 9): every free vertex is moved to the source surface and relaxed
// along it, poles kept fixed; the connectivity never changes.
//
// The paper smooths in local geodesic polar maps of the source and returns
// to 3D only at the end. pamesh takes the tangent-plane variant the
// prototype notes suggest: each iteration moves a vertex part of the way to
// the mean of its neighbours with the normal component removed (so the
// surface does not shrink), then puts it back on the source by an exact
// closest-point query through a bounding-volume hierarchy.
#pragma once

#include "convert/scalar_field.h"
#include "mesh/mesh.h"

namespace pam {

struct RefitOptions {
  std::uint32_t iterations = 10;
  double step = 0.5;     // fraction of the way to the neighbours' mean (0, 1]
  bool keep_poles = true;  // poles are neither smoothed nor projected
};

// Refit the positions of `pam` to `source` (a closed triangle mesh; the
// caller checks it). Changes positions only. Throws std::invalid_argument
// for options out of range. Cost O(iterations * V log m).
void refit(Mesh& pam, const TriangleMesh& source, const RefitOptions& options = {});

}  // namespace pam
