// libpam/convert — one conversion from start to end (§4): the choice of the
// scalar field (automatic, harmonic from constraints, a coordinate, or given
// values), its timing, and the slicing into a PAM. The C ABI translates its
// options into these and calls run_conversion.
#pragma once

#include "convert/auto_constraints.h"
#include "convert/convert_mesh.h"
#include "convert/scalar_field.h"
#include "convert/triangle_topology.h"
#include "mesh/progress.h"

#include <Eigen/Core>

#include <span>
#include <vector>

namespace pam {

enum class FieldKind {
  Automatic,   // harmonic, constraints from the protrusions (tips 1, one root 0 per part)
  Harmonic,    // harmonic from `constraints`
  Coordinate,  // <x, axis>
  Given,       // `values`, one per vertex
};

// Which field drives a conversion; the defaults are the library's.
struct FieldChoice {
  FieldKind kind = FieldKind::Automatic;
  AutoConstraintOptions automatic;       // FieldKind::Automatic
  FieldConstraints constraints;          // FieldKind::Harmonic
  Eigen::Vector3d axis{0.0, 1.0, 0.0};   // FieldKind::Coordinate
  std::span<const double> values;        // FieldKind::Given: one per vertex
};

// The field `choice` asks for on `mesh` (analysed as `topology`). Throws
// ConvertError: InvalidArgument (a given field of the wrong length,
// constraints the harmonic solve refuses), NonFinite (a given value); and
// FieldError for an unusable field. Cost: a sparse solve, O(n log n) for
// the automatic constraints. Polls `ticker` (if any) through the solve.
Eigen::VectorXd conversion_field(const TriangleMesh& mesh, const TriangleTopology& topology,
                                 const FieldChoice& choice, ProgressTicker* ticker = nullptr);

struct Conversion {
  ConvertResult result;
  double field_seconds = 0;  // wall-clock time of the analysis and the field
  // The triangle mesh as converted: the caller's without unused vertices,
  // each part facing outward (the source a PAM is refitted to), and the
  // caller's id of each of its vertices.
  TriangleMesh input;
  std::vector<std::uint32_t> input_vertex;
};

// Check `options`; prepare `mesh`: drop the vertices no face uses (their
// ids in constraints are mapped; a constraint on one is refused), check it
// (every problem class at once, analyse_triangles), and flip each closed
// part whose signed volume is negative (counted in the report's
// flipped_parts; with options.strict_orientation such a part is refused
// instead); compute the field, and convert. The progress callback (if any) also sees the field stage (fractions 0 to 1),
// and is called at least every 20 ms of work throughout, so a cancel is
// seen promptly however large the input.
// Throws ConvertError (InvalidMesh for an inward part under strict
// orientation; InvalidArgument for options out of range: slices
// outside 2..100000, a negative or non-finite target_edge or fit_tolerance,
// more than 64 fit rounds; Cancelled; the conversion's errors). Cost
// O(m log m + output).
Conversion run_conversion(const TriangleMesh& mesh, const FieldChoice& field,
                          const ConvertOptions& options);

}  // namespace pam
