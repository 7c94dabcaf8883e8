// libpam/mesh — building a pam::Mesh from polygon arrays: the closed-manifold
// checks of Definition 1 (iii) on raw input, then labelling (§3).
#pragma once

#include "mesh/errors.h"
#include "mesh/label.h"
#include "mesh/mesh.h"
#include "mesh/progress.h"
#include "mesh/violation.h"

#include <cstdint>
#include <span>
#include <stdexcept>
#include <vector>

namespace pam {

// A polygon mesh as flat arrays: positions (x,y,z per vertex), one size per
// face, and the faces' vertex indices concatenated.
struct PolygonArrays {
  std::vector<double> positions;
  std::vector<std::uint32_t> sizes;
  std::vector<std::uint32_t> indices;
};

// NotPamError, AmbiguousLabellingError, NonFiniteError: see mesh/errors.h.

// Check that polygon arrays describe a closed, consistently oriented,
// manifold mesh of triangles and quads with disc-like vertex stars and no
// unused vertex (Definition 1 (iii)). Returns the first violation (input
// ids) or an empty one. Cost O(c log c) for c corners.
// With allow_boundary, edges with one face are accepted (an open PAM's
// boundary loops) provided every boundary vertex's faces form one fan.
Violation check_polygons(std::span<const double> positions, std::span<const std::uint32_t> sizes,
                         std::span<const std::uint32_t> indices, bool allow_boundary = false);

// Build, label (§3) and validate a PAM. Throws NotPamError,
// AmbiguousLabellingError, NonFiniteError or std::invalid_argument (array
// sizes). Vertex and face ids equal input ids.
// With open_pam, boundary loops of rib edges are accepted (§3.1: a PAM
// feature to attach, or a model cut open).
// `ticker` (may be null) is polled between the check, the build, the
// labelling and the validation.
Mesh build_pam(std::span<const double> positions, std::span<const std::uint32_t> sizes,
               std::span<const std::uint32_t> indices, const LabelOptions& options = {},
               bool open_pam = false, ProgressTicker* ticker = nullptr);

// Build the OpenMesh connectivity only (input must pass check_polygons); all
// edges Unlabelled.
Mesh build_unlabelled(std::span<const double> positions, std::span<const std::uint32_t> sizes,
                      std::span<const std::uint32_t> indices, ProgressTicker* ticker = nullptr);

}  // namespace pam
