// libpam/convert — triangle mesh → PAM (§4): the whole pipeline.
//
//   field f → level placement → level-set embedding (half-open rule) →
//   band topology check, inserting levels until every band is a disc, a
//   cylinder or a pair of pants (handles and close saddles, §8) →
//   marching front (counts and samples per curve) → dual → labelling and
//   validation (Definition 1) → quality report.
//
// Each connected part of the input is converted on its own and the parts
// are returned as one PAM.
#pragma once

#include "convert/convert_error.h"
#include "convert/level_placement.h"
#include "convert/scalar_field.h"
#include "convert/triangle_topology.h"
#include "mesh/mesh.h"

#include <Eigen/Core>

#include <cstdint>
#include <functional>

namespace pam {

// Numbers equal pam_convert_stage in pam.h.
enum class ConvertStage : int { Field = 0, Embed = 1, Front = 2, Dual = 3, Validate = 4, Report = 5 };

struct ConvertOptions {
  std::uint32_t slices = 100;        // levels over each part's range of f
  double target_edge = 0;            // > 0: edge length along the curves; 0: square quads
  std::uint32_t zero_level_samples = 0;  // > 0: samples on the longest middle-level curve (the paper's control)
  bool adaptive_sampling = true;     // per-branch counts from the local perimeter
  LevelSpacing spacing = LevelSpacing::Surface;
  std::uint32_t max_refinements = 24;  // rounds of level insertion at bad bands
  // Error-driven slicing: while the PAM strays from the input by more than
  // fit_tolerance (a fraction of the bounding-box diagonal), insert levels
  // there and convert again, at most fit_rounds times. 0 disables.
  double fit_tolerance = 0.012;
  std::uint32_t fit_rounds = 6;
  bool report_distance = true;       // measure the two-sided distance (O(n log n))
  // run_conversion: refuse a part facing inward instead of flipping it.
  bool strict_orientation = false;
  // Called per stage with a fraction in [0, 1]; return false to cancel (the
  // call then throws ConvertError(Cancelled) and produces nothing).
  std::function<bool(ConvertStage, double)> progress;
};

struct ConvertReport {
  std::uint32_t triangles_in = 0, components = 0, genus = 0;
  std::uint32_t levels = 0;          // levels used, after refinement (summed over parts)
  std::uint32_t inserted_levels = 0; // levels added to separate critical points
  std::uint32_t faces = 0, quads = 0, triangles = 0, poles = 0, regions = 0, skeleton_nodes = 0;
  double diagonal = 0;               // bounding-box diagonal of the input
  double max_distance = 0, rms_distance = 0;  // two-sided, as fractions of the diagonal
  double seconds = 0;                // time of the conversion (field excluded)
  // Shading (face_quality): edges whose faces' normals are more than 120°
  // apart, in the PAM and in the input, and the worst quad's scaled Jacobian.
  std::uint32_t folded_edges = 0, input_folded_edges = 0;
  double worst_scaled_jacobian = 1;
  // What the input preparation did (run_conversion): parts converted as if
  // flipped (they faced inward), unused vertices dropped, polygons split.
  std::uint32_t flipped_parts = 0, dropped_vertices = 0, split_faces = 0;
};

struct ConvertResult {
  Mesh pam;
  ConvertReport report;
};

// Convert a closed triangle mesh with a per-vertex field. Throws
// ConvertError: InvalidMesh/NonFinite for bad input (see
// analyse_triangles), InvalidArgument for a field of the wrong size, a
// field constant on a part, or bad options; NonFinite for a NaN in the
// field; Cancelled; Failed when the field cannot be sliced (a degenerate
// critical point that neither levels nor separate_tied_vertices, the local
// perturbation the pipeline then applies to the field, can separate). Cost O(m log m + output).
ConvertResult convert_to_pam(const TriangleMesh& mesh, const Eigen::VectorXd& field, const ConvertOptions& options = {});

// The same with the input's checked adjacency, when the caller has it
// already (analyse_triangles of this very mesh): saves one O(m log m) check.
ConvertResult convert_to_pam(const TriangleMesh& mesh, const TriangleTopology& topology, const Eigen::VectorXd& field,
                             const ConvertOptions& options = {});

}  // namespace pam
