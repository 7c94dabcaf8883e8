// libpam/capi — status codes, error messages, versions and the violation
// record (pam.h "Version", "Status codes and errors", "Core types").
#include "capi/boundary.h"

using namespace pam::capi;

extern "C" {

const char* pam_version(void) { return "0.1.0"; }
int pam_version_number(void) { return PAM_VERSION_NUMBER; }
const char* pam_last_error_message(void) { return t_error.c_str(); }

// Both name functions read the integer the caller passed: a C caller may
// pass any int, and loading a value outside a C++ enum's range as that enum
// is undefined behaviour (UBSan: "load of value ... is not a valid value").
const char* pam_status_name(pam_status status) {
  switch (enum_value(status)) {
    case PAM_OK: return "PAM_OK";
    case PAM_ERR_INVALID_ARGUMENT: return "PAM_ERR_INVALID_ARGUMENT";
    case PAM_ERR_OUT_OF_RANGE: return "PAM_ERR_OUT_OF_RANGE";
    case PAM_ERR_BUFFER_TOO_SMALL: return "PAM_ERR_BUFFER_TOO_SMALL";
    case PAM_ERR_INVALID_MESH: return "PAM_ERR_INVALID_MESH";
    case PAM_ERR_NOT_PAM: return "PAM_ERR_NOT_PAM";
    case PAM_ERR_AMBIGUOUS_LABELLING: return "PAM_ERR_AMBIGUOUS_LABELLING";
    case PAM_ERR_NON_FINITE: return "PAM_ERR_NON_FINITE";
    case PAM_ERR_IO: return "PAM_ERR_IO";
    case PAM_ERR_NOTHING_TO_UNDO: return "PAM_ERR_NOTHING_TO_UNDO";
    case PAM_ERR_NOTHING_TO_REDO: return "PAM_ERR_NOTHING_TO_REDO";
    case PAM_ERR_GROUP_STATE: return "PAM_ERR_GROUP_STATE";
    case PAM_ERR_CANCELLED: return "PAM_ERR_CANCELLED";
    case PAM_ERR_OUT_OF_MEMORY: return "PAM_ERR_OUT_OF_MEMORY";
    case PAM_ERR_CONVERSION_FAILED: return "PAM_ERR_CONVERSION_FAILED";
    case PAM_ERR_INTERNAL: return "PAM_ERR_INTERNAL";
  }
  return "PAM_STATUS_UNKNOWN";
}

const char* pam_rule_name(pam_rule rule) {
  // pam::Rule's underlying type is int, so every int is a valid value of it.
  return pam::rule_name(pam::Rule(enum_value(rule)));
}

void pam_violation_init(pam_violation* v) {
  if (!v) return;
  std::memset(v, 0, sizeof(*v));
  v->struct_size = sizeof(*v);
  v->ids[0] = v->ids[1] = -1;
}

}  // extern "C"
