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
//
// On-surface vertices still leave every face a chord of the source: on a
// converted PAM, whose rib loops already sit where the error was largest
// (§4 refitting by slicing), relaxation alone cannot lower the distance and
// usually raises it a little. So after the relaxation come a few rounds of a
// least-squares fit along the vertex normals (beyond the paper): every
// source vertex and face centre, and every PAM face centre, pulls the PAM
// surface towards the other side at its closest point, spread over the
// nearest face's corners by barycentric weight. Vertices then sit up to half
// a chord's sag off the source, which halves the two-sided RMS distance on
// the shared test meshes. fit_rounds = 0 gives the paper's refit.
#pragma once

#include "convert/scalar_field.h"
#include "mesh/mesh.h"

#include <functional>

namespace pam {

struct RefitOptions {
  std::uint32_t iterations = 5;
  double step = 0.5;     // fraction of the way to the neighbours' mean (0, 1]
  bool keep_poles = true;  // poles are neither smoothed nor projected
  std::uint32_t fit_rounds = 4;  // least-squares normal fit rounds after the relaxation (0: none)
  // Called with a growing fraction in [0, 1] at least every 20 ms of work;
  // return false to cancel (refit then throws CancelledError and leaves the
  // PAM as it was). May be empty.
  std::function<bool(double)> progress;
};

// Refit the positions of `pam` to `source` (a closed triangle mesh; the
// caller checks it). Changes positions only, all at the end. Throws
// CancelledError when options.progress cancels, std::invalid_argument
// for options out of range (iterations or fit_rounds above 10000, step
// outside (0, 1]). Cost O(iterations * V log m + fit_rounds * (m log F +
// F log m)) for m source and F PAM triangles.
void refit(Mesh& pam, const TriangleMesh& source, const RefitOptions& options = {});

}  // namespace pam
