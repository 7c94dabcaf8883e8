// libpam/capi — the one boundary every pam.h entry point goes through: the
// handle structs, the exception -> pam_status table (`guarded`), options
// reading, buffer filling (query-then-fill), id checks, half-edge lookup and
// the "needs a closed, valid PAM" pre-check. Each noun's .cpp translates its
// arguments with these and calls libpam; it computes nothing itself.
#pragma once

#include "pam.h"

#include "mesh/errors.h"
#include "mesh/triangle_mesh.h"
#include "io/mesh_files.h"
#include "journal/journal.h"
#include "mesh/build_mesh.h"
#include "mesh/mesh.h"
#include "mesh/validate.h"
#include "rig/rig.h"
#include "sculpt/pick_index.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <functional>
#include <initializer_list>
#include <memory>
#include <new>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

struct pam_mesh {
  pam::Mesh mesh;
  pam::Journal journal;
  // The triangle mesh the PAM was made from (or was given later), for
  // pam_mesh_refit without a source. Immutable once kept, so clones share
  // it; deliberately outside the journal: undo and redo never change it.
  std::shared_ptr<const pam::TriangleMesh> source;
  // The picking BVH of the §6 tools (a cache that follows the mesh through
  // its change counters; never part of the journal).
  pam::PickIndex picks;
  // Open branch edits (pam_branch_edit) working on this mesh, and the
  // journal's group depth with the edit's groups open (the app may nest its
  // own groups above them, not close them).
  int open_edits = 0;
  std::size_t edit_group_depth = 0;
  // An active gesture (pam_gesture) on this mesh: every entry point taking
  // the mesh as a non-const pam_mesh* is refused meanwhile (see need()).
  bool gesture_active = false;
};

// The rig of §5 (pam::Rig holds everything; the handle only owns it).
struct pam_rig {
  pam::Rig rig;
};

// A quad mesh of §5 (pam_quad_mesh_create), computed once.
struct pam_quad_mesh {
  pam::PolygonArrays arrays;
};

namespace pam::capi {

// The reason for the last failure on this thread (pam_last_error_message).
extern thread_local std::string t_error;

inline pam_status fail(pam_status status, std::string message) {
  t_error = std::move(message);
  return status;
}

// A refusal raised inside an entry point: `guarded` turns it into its status
// and "fn: message". Thrown before anything changes, so a refused call is a
// no-op (DESIGN: operations are transactions).
struct Failure {
  pam_status status;
  std::string message;
};

[[noreturn]] inline void raise(pam_status status, std::string message) {
  throw Failure{status, std::move(message)};
}

// The message is only built when the condition fails (some checks sit in
// per-vertex loops).
#define PAM_REQUIRE(cond, msg) \
  do {                         \
    if (!(cond)) ::pam::capi::raise(PAM_ERR_INVALID_ARGUMENT, (msg)); \
  } while (0)

// Runs `body`, mapping every exception to a status and a message prefixed by
// the entry point's name: the only place where C++ errors become statuses.
template <class F>
pam_status guarded(const char* fn, F&& body) noexcept {
  const auto named = [fn](const char* what) { return std::string(fn) + ": " + what; };
  try {
    return body();
  } catch (const Failure& e) {
    return fail(e.status, std::string(fn) + ": " + e.message);
  } catch (const pam::ConvertError& e) {
    static const pam_status status[] = {PAM_ERR_INVALID_MESH, PAM_ERR_NON_FINITE,
                                        PAM_ERR_INVALID_ARGUMENT, PAM_ERR_CANCELLED,
                                        PAM_ERR_CONVERSION_FAILED};
    return fail(status[int(e.kind)], named(e.what()));
  } catch (const pam::NotPamError& e) {
    return fail(e.mesh_level ? PAM_ERR_INVALID_MESH : PAM_ERR_NOT_PAM, named(e.what()));
  } catch (const pam::AmbiguousLabellingError& e) {
    return fail(PAM_ERR_AMBIGUOUS_LABELLING, named(e.what()));
  } catch (const pam::NonFiniteError& e) {
    return fail(PAM_ERR_NON_FINITE, named(e.what()));
  } catch (const pam::OutOfRangeError& e) {
    return fail(PAM_ERR_OUT_OF_RANGE, named(e.what()));
  } catch (const pam::IoError& e) {
    return fail(PAM_ERR_IO, named(e.what()));
  } catch (const std::invalid_argument& e) {
    return fail(PAM_ERR_INVALID_ARGUMENT, named(e.what()));
  } catch (const std::domain_error& e) {
    // libpam's operations refuse an edit that would break Definition 1 so.
    return fail(PAM_ERR_NOT_PAM, named(e.what()));
  } catch (const std::bad_alloc&) {
    return fail(PAM_ERR_OUT_OF_MEMORY, named("out of memory"));
  } catch (const std::exception& e) {
    return fail(PAM_ERR_INTERNAL, std::string(fn) + ": internal error: " + e.what());
  } catch (...) {
    return fail(PAM_ERR_INTERNAL, std::string(fn) + ": internal error");
  }
}

// --- progress -----------------------------------------------------------------

// A C fraction callback (may be NULL) as libpam's progress function: nonzero
// from the caller cancels, which libpam turns into CancelledError
// (PAM_ERR_CANCELLED).
inline std::function<bool(double)> fraction_callback(pam_fraction_fn fn, void* user) {
  if (!fn) return {};
  return [fn, user](double fraction) { return fn(fraction, user) == 0; };
}

// --- options ------------------------------------------------------------------

// The smallest struct_size each options struct accepts: the size of its first
// released layout (0.1). Fields are only ever appended, so these never change.
template <class T>
struct OptionsTraits;

// One versioning rule for every input options struct: start from the
// library's defaults (`init`) and copy min(struct_size, sizeof) bytes of the
// caller's struct over them, so an older client's struct leaves the newer
// fields at their defaults and a newer client's extra fields are ignored.
// NULL means defaults. Raises PAM_ERR_INVALID_ARGUMENT, naming `name`, for a
// struct_size below the first released size.
template <class T>
T read_options(const T* given, const char* name = "options") {
  T o;
  OptionsTraits<T>::init(&o);
  if (!given) return o;
  if (given->struct_size < OptionsTraits<T>::v0_1_size)
    raise(PAM_ERR_INVALID_ARGUMENT,
          std::string(name) + "->struct_size is " + std::to_string(given->struct_size) +
              ", below " + std::to_string(OptionsTraits<T>::v0_1_size) + " (" + OptionsTraits<T>::type_name +
              " of pamesh 0.1); initialise it with " + OptionsTraits<T>::init_name + "()");
  std::memcpy(static_cast<void*>(&o), given, std::min(given->struct_size, sizeof(T)));
  o.struct_size = sizeof(T);
  return o;
}

#define PAM_OPTIONS_TRAITS(T, first_size)                                   \
  template <>                                                               \
  struct OptionsTraits<T> {                                                 \
    static constexpr std::size_t v0_1_size = (first_size);                  \
    static constexpr const char* type_name = #T;                            \
    static constexpr const char* init_name = #T "_init";                    \
    static void init(T* o) { T##_init(o); }                                 \
  };
PAM_OPTIONS_TRAITS(pam_label_options, sizeof(pam_label_options))
PAM_OPTIONS_TRAITS(pam_capsule_options, sizeof(pam_capsule_options))
PAM_OPTIONS_TRAITS(pam_torus_options, sizeof(pam_torus_options))
PAM_OPTIONS_TRAITS(pam_junction_options, sizeof(pam_junction_options))
// 0.1 was published with validate's check_positions, glTF's first two fields
// and refit's first four; the fields after them were appended within 0.1.
PAM_OPTIONS_TRAITS(pam_validate_options,
                   offsetof(pam_validate_options, check_positions) + sizeof(int))
PAM_OPTIONS_TRAITS(pam_gltf_options, offsetof(pam_gltf_options, rig))
PAM_OPTIONS_TRAITS(pam_convert_options, offsetof(pam_convert_options, strict_orientation))  // 0.2 appended
PAM_OPTIONS_TRAITS(pam_rig_options, sizeof(pam_rig_options))
PAM_OPTIONS_TRAITS(pam_quad_options, sizeof(pam_quad_options))
PAM_OPTIONS_TRAITS(pam_simplify_options, sizeof(pam_simplify_options))
PAM_OPTIONS_TRAITS(pam_refit_options, offsetof(pam_refit_options, fit_rounds))
PAM_OPTIONS_TRAITS(pam_subdivide_options, sizeof(pam_subdivide_options))  // new in 0.2
PAM_OPTIONS_TRAITS(pam_shape_options, sizeof(pam_shape_options))          // new in 0.2
PAM_OPTIONS_TRAITS(pam_branch_options, sizeof(pam_branch_options))        // new in 0.2
PAM_OPTIONS_TRAITS(pam_camera, sizeof(pam_camera))                        // new in 0.2
PAM_OPTIONS_TRAITS(pam_gesture_options, sizeof(pam_gesture_options))      // new in 0.2
#undef PAM_OPTIONS_TRAITS

// Output structs follow the same rule: the caller's struct_size (at least
// the first released size) says how much of the struct it has; the library
// writes min(struct_size, sizeof) bytes and stores that count in struct_size.
template <class T>
struct OutputTraits;
#define PAM_OUTPUT_TRAITS(T, first_size)                   \
  template <>                                              \
  struct OutputTraits<T> {                                 \
    static constexpr std::size_t v0_1_size = (first_size); \
    static constexpr const char* type_name = #T;           \
  };
PAM_OUTPUT_TRAITS(pam_counts, sizeof(pam_counts))
PAM_OUTPUT_TRAITS(pam_journal_info, sizeof(pam_journal_info))
PAM_OUTPUT_TRAITS(pam_convert_report, offsetof(pam_convert_report, folded_edges))  // 0.2 appended
PAM_OUTPUT_TRAITS(pam_violation, sizeof(pam_violation))
PAM_OUTPUT_TRAITS(pam_hit, sizeof(pam_hit))                      // new in 0.2
PAM_OUTPUT_TRAITS(pam_sculpt_result, sizeof(pam_sculpt_result))  // new in 0.2
PAM_OUTPUT_TRAITS(pam_gesture_result, sizeof(pam_gesture_result))  // new in 0.2
#undef PAM_OUTPUT_TRAITS

// PAM_ERR_INVALID_ARGUMENT, naming `name`, unless out is NULL or its
// struct_size covers the first released size. Called before any work.
template <class T>
void check_output(const T* out, const char* name) {
  if (out && out->struct_size < OutputTraits<T>::v0_1_size)
    raise(PAM_ERR_INVALID_ARGUMENT,
          std::string(name) + "->struct_size is " + std::to_string(out->struct_size) + ", below " +
              std::to_string(OutputTraits<T>::v0_1_size) + " (" + OutputTraits<T>::type_name +
              " of pamesh 0.1); set it to sizeof(" + OutputTraits<T>::type_name + ")");
}

// Writes `value` into the checked *out by the output rule.
template <class T>
void write_output(T* out, T value) {
  const std::size_t n = std::min(out->struct_size, sizeof(T));
  value.struct_size = n;
  std::memcpy(static_cast<void*>(out), &value, n);
}

// An enum field as the integer the caller stored: loading a value outside the
// enum's range as the enum type is undefined behaviour in C++.
template <class E>
int enum_value(const E& field) {
  static_assert(std::is_enum_v<E> && sizeof(E) == sizeof(int));
  int raw = 0;
  std::memcpy(&raw, &field, sizeof raw);
  return raw;
}

// --- buffers ------------------------------------------------------------------

// *out_count = n; out_count must not be NULL (`name` names it).
inline void set_count(std::size_t* out_count, std::size_t n, const char* name = "out_count") {
  if (!out_count) raise(PAM_ERR_INVALID_ARGUMENT, std::string(name) + " is NULL");
  *out_count = n;
}

// One output buffer of a query-then-fill call: given (non-NULL), its capacity
// and the count needed, in elements.
struct Buffer {
  const void* data;
  std::size_t capacity;
  std::size_t needed;
  const char* what;  // "positions", "sizes", ...
};

// The one capacity rule: every given buffer must hold its count, else
// PAM_ERR_BUFFER_TOO_SMALL naming each short buffer, and nothing is written.
// NULL buffers are queries. True when at least one buffer is given (fill it).
inline bool check_buffers(std::initializer_list<Buffer> buffers) {
  std::string shortfall;
  bool any = false;
  for (const Buffer& b : buffers) {
    if (!b.data) continue;
    any = true;
    if (b.capacity < b.needed)
      shortfall += std::string(shortfall.empty() ? "" : "; ") + b.what + " buffer holds " +
                   std::to_string(b.capacity) + ", " + std::to_string(b.needed) + " needed";
  }
  if (!shortfall.empty()) raise(PAM_ERR_BUFFER_TOO_SMALL, shortfall);
  return any;
}

// Query-then-fill of one buffer: sets the count, checks the capacity, and
// calls fill(out) when a buffer is given.
template <class T, class Fill>
pam_status fill_buffer(T* out, std::size_t capacity, std::size_t* out_count, std::size_t n,
                       Fill&& fill) {
  set_count(out_count, n);
  if (check_buffers({{out, capacity, n, "the"}})) fill(out);
  return PAM_OK;
}

template <class T, class Src>
pam_status copy_array(T* out, std::size_t capacity, std::size_t* out_count, const Src& src) {
  return fill_buffer(out, capacity, out_count, src.size(), [&](T* p) {
    for (std::size_t i = 0; i < src.size(); ++i) p[i] = T(src[i]);
  });
}

// A triangle mesh into query-then-fill arrays (capacities in vertices and
// triangles).
void fill_triangle_arrays(const pam::TriangleMesh& t, double* out_positions,
                          std::size_t vertex_capacity, std::size_t* out_vertex_count,
                          std::uint32_t* out_triangles, std::size_t triangle_capacity,
                          std::size_t* out_triangle_count);

// --- handles and ids ------------------------------------------------------------

template <class H>
const H& need(const H* handle, const char* name) {
  if (!handle) raise(PAM_ERR_INVALID_ARGUMENT, std::string(name) + " is NULL");
  return *handle;
}
template <class H>
H& need(H* handle, const char* name) {
  if (!handle) raise(PAM_ERR_INVALID_ARGUMENT, std::string(name) + " is NULL");
  return *handle;
}
// A mutable mesh handle: refused (PAM_ERR_GROUP_STATE) while a gesture is
// active on it, since the gesture owns its positions until end or cancel
// and every entry point taking a non-const pam_mesh* may change the mesh,
// its journal or its pick index. Reading entry points take a const
// pam_mesh* and use the template above.
inline pam_mesh& need(pam_mesh* handle, const char* name) {
  if (!handle) raise(PAM_ERR_INVALID_ARGUMENT, std::string(name) + " is NULL");
  if (handle->gesture_active)
    raise(PAM_ERR_GROUP_STATE, std::string("a gesture is active on ") + name + "; end or cancel it first");
  return *handle;
}
#define PAM_NEED_MESH() ::pam::capi::need(mesh, "mesh")

// PAM_ERR_OUT_OF_RANGE naming the first id that is not a vertex / face.
void check_vertices(const pam::Mesh& mesh, std::initializer_list<std::uint32_t> ids);
void check_face(const pam::Mesh& mesh, std::uint32_t face);
void check_loop(const pam::Mesh& mesh, std::uint32_t loop);

// The C camera as the core's (NULL refused; then pam::make_camera's checks:
// non-finite entries, singular matrices, an empty viewport). O(1).
pam::Camera camera_of(const pam_camera* camera);

// The half-edge a -> b (ids checked; PAM_ERR_OUT_OF_RANGE when not adjacent).
pam::HH halfedge(const pam::Mesh& mesh, std::uint32_t a, std::uint32_t b);
// As halfedge, but it must be a boundary half-edge in its loop's direction
// (PAM_ERR_INVALID_ARGUMENT naming `what`).
pam::HH boundary_halfedge(const pam::Mesh& mesh, std::uint32_t a, std::uint32_t b,
                          const std::string& what);

// PAM_ERR_NON_FINITE naming `name`[i] unless all n values are finite.
void check_finite(const double* values, std::size_t n, const char* name);

// The one pre-check of the §5 methods, the rig and quad export: a closed,
// valid PAM (PAM_ERR_NOT_PAM "<what> needs a closed, valid PAM: ...").
void require_valid_pam(const pam::Mesh& mesh, const char* what);

pam_status make_handle(pam_mesh** out, pam::Mesh mesh,
                       std::shared_ptr<const pam::TriangleMesh> source = nullptr);

// --- translations ---------------------------------------------------------------

pam::LabelOptions to_label_options(const pam_label_options* options);

// Write v into *out (if not NULL) by the output-struct rule.
void fill_violation(pam_violation* out, const pam::Violation& v);
// An output struct's struct_size must cover its first released size.
void check_violation_size(const pam_violation* out);

// Runs build (which may throw NotPamError) and copies the violation out.
template <class F>
auto with_violation(pam_violation* violation, F&& build) {
  check_violation_size(violation);
  try {
    return build();
  } catch (const pam::NotPamError& e) {
    fill_violation(violation, e.violation);
    throw;
  }
}

// Triangle arrays into a TriangleMesh; indices and finiteness are checked
// here so the message names the C argument.
pam::TriangleMesh triangle_input(const double* positions, std::size_t vertex_count,
                                 const std::uint32_t* triangles, std::size_t triangle_count);
// Positions only (n x 3), checked finite.
Eigen::MatrixX3d position_input(const double* positions, std::size_t vertex_count);

}  // namespace pam::capi
