// libpam/convert — the error of the conversion pipeline (§4): what went
// wrong, as a kind the C ABI maps to a pam_status, and a message naming it.
#pragma once

#include "mesh/violation.h"

#include <stdexcept>
#include <string>

namespace pam {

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
