// cli/common.h — what every pamesh command shares: exit codes, ownership of
// the C ABI's handles, status and error printing, strict number parsing and
// query-then-fill reading of the ABI's arrays. The tool is a plain user of
// pam.h (it includes nothing else of the library), so it doubles as a check
// that the public API is enough to convert, inspect and export a PAM.
#pragma once

#include <pam.h>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace pamesh::cli {

// Exit status: 0 success (info: the file is a valid PAM), 1 not a PAM or
// any other failure, 2 bad usage.
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;
inline constexpr int kExitUsage = 2;

struct MeshDeleter {
  void operator()(pam_mesh* m) const { pam_mesh_destroy(m); }
};
using MeshPtr = std::unique_ptr<pam_mesh, MeshDeleter>;

struct RigDeleter {
  void operator()(pam_rig* r) const { pam_rig_destroy(r); }
};
using RigPtr = std::unique_ptr<pam_rig, RigDeleter>;

// Prints "pamesh: CONTEXT: <the library's reason for the last failure on
// this thread> [STATUS_NAME]" to stderr. Call it right after the failed call.
void print_error(const std::string& context, pam_status status);

// Prints "not a PAM: RULE (element ids): message" to stdout (what `info`
// reports about a file, so it is output, not an error).
void print_violation(const pam_violation& v);

// Strict parsing of a whole argument. parse_u32: decimal digits only (no
// sign, no spaces), at most UINT32_MAX. parse_finite: a finite double with
// nothing after it. Both leave `out` unchanged and return false otherwise.
bool parse_u32(std::string_view s, std::uint32_t& out);
bool parse_finite(std::string_view s, double& out);

// `value` as the help and the reports print numbers: the shortest of %g
// that reads back as the same double (0.25, 180, 1e-06, 0.1 as 0.1).
std::string format_number(double value);

// The file name's extension, lower case, with its dot ("" if none).
std::string lower_extension(const std::string& path);

// Query-then-fill for the ABI's array getters, `get(buffer, capacity,
// &count)` with capacity in elements of `items_per_element` values: asks
// the count, sizes `out` and fills it. Prints the library's reason naming
// `what` and returns false on failure (out is then unspecified).
template <class T, class Get>
bool fetch(std::vector<T>& out, std::size_t items_per_element, Get get, const char* what) {
  std::size_t count = 0;
  pam_status st = get(nullptr, 0, &count);
  if (st == PAM_OK) {
    out.resize(count * items_per_element);
    st = get(out.data(), count, &count);
  }
  if (st != PAM_OK) {
    print_error(std::string("cannot read the ") + what, st);
    return false;
  }
  return true;
}

}  // namespace pamesh::cli
