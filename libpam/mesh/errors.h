// libpam/mesh — the exception types of libpam, in one place. Each names a
// class of failure that the C ABI maps to one pam_status (libpam/capi/
// boundary.h holds that table); libpam itself never sees pam_status.
#pragma once

#include "mesh/violation.h"

#include <stdexcept>
#include <string>
#include <utility>

namespace pam {

// Thrown for input that is not a PAM; carries the violation (ids are input ids).
struct NotPamError : std::runtime_error {
  Violation violation;
  bool mesh_level;  // true: not a closed manifold tri/quad mesh (PAM_ERR_INVALID_MESH)
  NotPamError(Violation v, bool mesh_level_)
      : std::runtime_error(v.message), violation(std::move(v)), mesh_level(mesh_level_) {}
};

// Thrown when labelling has several solutions (PAM_ERR_AMBIGUOUS_LABELLING).
struct AmbiguousLabellingError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Thrown for NaN/inf input coordinates or results (PAM_ERR_NON_FINITE).
struct NonFiniteError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// An element id that does not exist (PAM_ERR_OUT_OF_RANGE). A distinct type,
// not std::out_of_range, so a bug's std::vector::at is never mistaken for it.
struct OutOfRangeError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Missing/unreadable/unwritable file or unsupported extension (PAM_ERR_IO).
struct IoError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The error of the conversion pipeline (§4): what went wrong, as a kind the C
// ABI maps to a pam_status, and a message naming it.
enum class ConvertErrorKind {
  InvalidMesh,      // open, non-manifold, degenerate or duplicate faces (PAM_ERR_INVALID_MESH)
  NonFinite,        // NaN or infinite coordinates or field values (PAM_ERR_NON_FINITE)
  InvalidArgument,  // constraints, field size, options (PAM_ERR_INVALID_ARGUMENT)
  Cancelled,        // the progress callback asked to stop (PAM_ERR_CANCELLED)
  Failed,           // the field cannot be sliced into a PAM (PAM_ERR_CONVERSION_FAILED)
};

struct ConvertError : std::runtime_error {
  ConvertErrorKind kind;
  Rule rule;  // for InvalidMesh: the violated rule of the input check
  ConvertError(ConvertErrorKind k, const std::string& message, Rule r = Rule::None)
      : std::runtime_error(message), kind(k), rule(r) {}
};

}  // namespace pam
