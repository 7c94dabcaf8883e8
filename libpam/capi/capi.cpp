// libpam/capi — the implementation of pam.h: handles, status codes,
// thread-local messages and caller-allocated buffers. Every entry point
// catches everything, so no C++ exception crosses the C boundary.
#include "pam.h"

#include "convert/auto_constraints.h"
#include "convert/convert_mesh.h"
#include "convert/scalar_field.h"
#include "convert/triangle_topology.h"
#include "examples/implicit_creature.h"
#include "io/gltf_export.h"
#include "io/mesh_files.h"
#include "journal/journal.h"
#include "mesh/build_mesh.h"
#include "mesh/fixtures.h"
#include "mesh/skeleton_queries.h"
#include "mesh/validate.h"
#include "ops/attach_feature.h"
#include "ops/cap.h"
#include "ops/contract_coregion.h"
#include "ops/contract_region.h"
#include "ops/refine_coregion.h"
#include "ops/incise.h"
#include "ops/refine_region.h"
#include "ops/remove_feature.h"
#include "ops/split_component.h"
#include "ops/stitch.h"
#include "process/catmull_clark.h"
#include "process/polar_subdivision.h"
#include "process/pole_quadrangulation.h"
#include "process/refit.h"
#include "process/simplify.h"
#include "rig/animation_skeleton.h"
#include "rig/pose_skin.h"
#include "rig/skin_weights.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <type_traits>
#include <initializer_list>
#include <memory>
#include <new>
#include <optional>
#include <string>
#include <vector>

struct pam_mesh {
  pam::Mesh mesh;
  pam::Journal journal;
  // The triangle mesh the PAM was made from (or was given later), for
  // pam_mesh_refit without a source. Immutable once kept, so clones share
  // it; deliberately outside the journal: undo and redo never change it.
  std::shared_ptr<const pam::TriangleMesh> source;
};

// The rig of §5, self-contained: the hierarchy S, the animation skeleton A,
// the weights and the rest positions they were made for (copied, so the
// mesh may change or go away).
struct pam_rig {
  pam::JointHierarchy hierarchy;
  pam::AnimationSkeleton skeleton;
  pam::SkinWeights weights;
  std::vector<double> rest;  // 3 per vertex
};

namespace {

thread_local std::string t_error;

pam_status fail(pam_status status, std::string message) {
  t_error = std::move(message);
  return status;
}

// Runs `body`, mapping every exception to a status and message.
template <class F>
pam_status guarded(const char* fn, F&& body) noexcept {
  try {
    return body();
  } catch (const pam::ConvertError& e) {
    static const pam_status status[] = {PAM_ERR_INVALID_MESH, PAM_ERR_NON_FINITE, PAM_ERR_INVALID_ARGUMENT,
                                        PAM_ERR_CANCELLED, PAM_ERR_CONVERSION_FAILED};
    return fail(status[int(e.kind)], std::string(fn) + ": " + e.what());
  } catch (const pam::NotPamError& e) {
    return fail(e.mesh_level ? PAM_ERR_INVALID_MESH : PAM_ERR_NOT_PAM,
                std::string(fn) + ": " + e.what());
  } catch (const pam::AmbiguousLabellingError& e) {
    return fail(PAM_ERR_AMBIGUOUS_LABELLING, std::string(fn) + ": " + e.what());
  } catch (const pam::NonFiniteError& e) {
    return fail(PAM_ERR_NON_FINITE, std::string(fn) + ": " + e.what());
  } catch (const pam::IoError& e) {
    return fail(PAM_ERR_IO, std::string(fn) + ": " + e.what());
  } catch (const std::invalid_argument& e) {
    return fail(PAM_ERR_INVALID_ARGUMENT, std::string(fn) + ": " + e.what());
  } catch (const std::bad_alloc&) {
    return fail(PAM_ERR_OUT_OF_MEMORY, std::string(fn) + ": out of memory");
  } catch (const std::exception& e) {
    return fail(PAM_ERR_INTERNAL, std::string(fn) + ": internal error: " + e.what());
  } catch (...) {
    return fail(PAM_ERR_INTERNAL, std::string(fn) + ": internal error");
  }
}

void fill_violation(pam_violation* out, const pam::Violation& v) {
  if (!out) return;
  out->struct_size = sizeof(pam_violation);
  out->rule = pam_rule(int(v.rule));
  out->element = pam_element(int(v.element));
  out->ids[0] = v.ids[0];
  out->ids[1] = v.ids[1];
  std::snprintf(out->message, sizeof(out->message), "%s", v.message.c_str());
}

// Options structs: NULL means defaults; otherwise struct_size must cover at
// least the fields of version 0.1.
template <class T>
bool options_ok(const T* o, std::size_t min_size, const char* fn, const char* name) {
  if (o && o->struct_size < min_size) {
    fail(PAM_ERR_INVALID_ARGUMENT, std::string(fn) + ": " + name +
                                       "->struct_size is " + std::to_string(o->struct_size) +
                                       "; initialise it with the matching _options_init()");
    return false;
  }
  return true;
}

#define PAM_REQUIRE(cond, fn, msg) \
  if (!(cond)) return fail(PAM_ERR_INVALID_ARGUMENT, std::string(fn) + ": " + (msg))

pam::LabelOptions to_label_options(const pam_label_options* o) {
  pam::LabelOptions l;
  if (o) {
    l.seed_a = o->seed_vertex_a;
    l.seed_b = o->seed_vertex_b;
    // A C caller may store any int in the enum field; reading it as the C++
    // enum type would be undefined for values outside it, so read the bytes.
    static_assert(sizeof(pam_edge_kind) == sizeof(int));
    int kind = 0;
    std::memcpy(&kind, &o->seed_kind, sizeof kind);
    if (kind != PAM_EDGE_RIB && kind != PAM_EDGE_SPINE)
      throw std::invalid_argument("seed_kind must be PAM_EDGE_RIB or PAM_EDGE_SPINE, got " + std::to_string(kind));
    l.seed_kind = kind == PAM_EDGE_RIB ? pam::EdgeKind::Rib : pam::EdgeKind::Spine;
  }
  return l;
}

// Query-then-fill: NULL buffer with capacity 0 reports the count only.
template <class T, class Fill>
pam_status fill_buffer(T* out, std::size_t capacity, std::size_t* out_count, std::size_t n,
                       const char* fn, Fill&& fill) {
  if (!out_count) return fail(PAM_ERR_INVALID_ARGUMENT, std::string(fn) + ": out_count is NULL");
  *out_count = n;
  if (!out) return PAM_OK;
  if (capacity < n)
    return fail(PAM_ERR_BUFFER_TOO_SMALL, std::string(fn) + ": buffer holds " +
                                              std::to_string(capacity) + " entries, " +
                                              std::to_string(n) + " needed");
  fill(out);
  return PAM_OK;
}

template <class T, class Src>
pam_status copy_array(T* out, size_t capacity, size_t* out_count, const Src& src, const char* fn) {
  return fill_buffer(out, capacity, out_count, src.size(), fn, [&](T* p) {
    for (std::size_t i = 0; i < src.size(); ++i) p[i] = T(src[i]);
  });
}

// PAM_OK if every id names a vertex of `mesh`, else PAM_ERR_OUT_OF_RANGE
// naming the first bad one.
pam_status check_vertices(const char* fn, const pam_mesh* mesh, std::initializer_list<uint32_t> ids) {
  const std::size_t nv = mesh->mesh.n_vertices();
  for (uint32_t v : ids)
    if (v >= nv)
      return fail(PAM_ERR_OUT_OF_RANGE, std::string(fn) + ": vertex " + std::to_string(v) +
                                            " out of range (" + std::to_string(nv) + " vertices)");
  return PAM_OK;
}

pam_status make_handle(pam_mesh** out, pam::Mesh mesh,
                       std::shared_ptr<const pam::TriangleMesh> source = nullptr) {
  *out = new pam_mesh{std::move(mesh), {}, std::move(source)};
  return PAM_OK;
}

}  // namespace

extern "C" {

const char* pam_version(void) { return "0.1.0"; }
int pam_version_number(void) { return PAM_VERSION_NUMBER; }
const char* pam_last_error_message(void) { return t_error.c_str(); }

const char* pam_status_name(pam_status status) {
  switch (status) {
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

const char* pam_rule_name(pam_rule rule) { return pam::rule_name(pam::Rule(int(rule))); }

void pam_violation_init(pam_violation* v) {
  if (!v) return;
  std::memset(v, 0, sizeof(*v));
  v->struct_size = sizeof(*v);
  v->ids[0] = v->ids[1] = -1;
}

void pam_label_options_init(pam_label_options* o) {
  if (!o) return;
  o->struct_size = sizeof(*o);
  o->seed_vertex_a = o->seed_vertex_b = -1;
  o->seed_kind = PAM_EDGE_RIB;
}
void pam_capsule_options_init(pam_capsule_options* o) {
  if (o) *o = {sizeof(*o), 4, 8, 1.0, 4.0};
}
void pam_torus_options_init(pam_torus_options* o) {
  if (o) *o = {sizeof(*o), 16, 8, 2.0, 0.5, 1};
}
void pam_junction_options_init(pam_junction_options* o) {
  if (o) *o = {sizeof(*o), 3, 3, 3.0, 0.6};
}
void pam_validate_options_init(pam_validate_options* o) {
  if (o) *o = {sizeof(*o), 1, 0};
}
void pam_gltf_options_init(pam_gltf_options* o) {
  if (o) *o = {sizeof(*o), 1, -1, nullptr};
}

// --- creation ---------------------------------------------------------------

pam_status pam_mesh_create_from_polygons(pam_mesh** out, pam_violation* violation,
                                         const double* positions, size_t vertex_count,
                                         const uint32_t* face_sizes, size_t face_count,
                                         const uint32_t* face_indices, size_t index_count,
                                         const pam_label_options* options) {
  const char* fn = "pam_mesh_create_from_polygons";
  return guarded(fn, [&]() -> pam_status {
    PAM_REQUIRE(out, fn, "out is NULL");
    PAM_REQUIRE(positions || vertex_count == 0, fn, "positions is NULL");
    PAM_REQUIRE(face_sizes || face_count == 0, fn, "face_sizes is NULL");
    PAM_REQUIRE(face_indices || index_count == 0, fn, "face_indices is NULL");
    if (!options_ok(options, sizeof(pam_label_options), fn, "options")) return PAM_ERR_INVALID_ARGUMENT;
    try {
      pam::Mesh m = pam::build_pam({positions, 3 * vertex_count}, {face_sizes, face_count},
                                   {face_indices, index_count}, to_label_options(options));
      return make_handle(out, std::move(m));
    } catch (const pam::NotPamError& e) {
      fill_violation(violation, e.violation);
      throw;
    }
  });
}

pam_status pam_mesh_create_from_file(pam_mesh** out, pam_violation* violation, const char* path,
                                     const pam_label_options* options) {
  const char* fn = "pam_mesh_create_from_file";
  return guarded(fn, [&]() -> pam_status {
    PAM_REQUIRE(out, fn, "out is NULL");
    PAM_REQUIRE(path, fn, "path is NULL");
    if (!options_ok(options, sizeof(pam_label_options), fn, "options")) return PAM_ERR_INVALID_ARGUMENT;
    try {
      return make_handle(out, pam::load_mesh(path, to_label_options(options)));
    } catch (const pam::NotPamError& e) {
      fill_violation(violation, e.violation);
      throw;
    }
  });
}

pam_status pam_mesh_clone(pam_mesh** out, const pam_mesh* mesh) {
  const char* fn = "pam_mesh_clone";
  return guarded(fn, [&]() -> pam_status {
    PAM_REQUIRE(out, fn, "out is NULL");
    PAM_REQUIRE(mesh, fn, "mesh is NULL");
    return make_handle(out, mesh->mesh, mesh->source);
  });
}

void pam_mesh_destroy(pam_mesh* mesh) { delete mesh; }

pam_status pam_mesh_create_capsule(pam_mesh** out, const pam_capsule_options* o) {
  const char* fn = "pam_mesh_create_capsule";
  return guarded(fn, [&]() -> pam_status {
    PAM_REQUIRE(out, fn, "out is NULL");
    if (!options_ok(o, sizeof(pam_capsule_options), fn, "options")) return PAM_ERR_INVALID_ARGUMENT;
    pam_capsule_options d;
    pam_capsule_options_init(&d);
    if (!o) o = &d;
    return make_handle(out, pam::make_capsule(o->rib_loops, o->spines, o->radius, o->length));
  });
}

pam_status pam_mesh_create_torus(pam_mesh** out, const pam_torus_options* o) {
  const char* fn = "pam_mesh_create_torus";
  return guarded(fn, [&]() -> pam_status {
    PAM_REQUIRE(out, fn, "out is NULL");
    if (!options_ok(o, sizeof(pam_torus_options), fn, "options")) return PAM_ERR_INVALID_ARGUMENT;
    pam_torus_options d;
    pam_torus_options_init(&d);
    if (!o) o = &d;
    return make_handle(out, pam::make_torus(o->major_segments, o->minor_segments, o->major_radius,
                                            o->minor_radius, o->ribs_around_tube != 0));
  });
}

pam_status pam_mesh_create_octahedron(pam_mesh** out, double size, int pole_axis) {
  const char* fn = "pam_mesh_create_octahedron";
  return guarded(fn, [&]() -> pam_status {
    PAM_REQUIRE(out, fn, "out is NULL");
    return make_handle(out, pam::make_octahedron(size, pole_axis));
  });
}

pam_status pam_mesh_create_junction(pam_mesh** out, const pam_junction_options* o) {
  const char* fn = "pam_mesh_create_junction";
  return guarded(fn, [&]() -> pam_status {
    PAM_REQUIRE(out, fn, "out is NULL");
    if (!options_ok(o, sizeof(pam_junction_options), fn, "options")) return PAM_ERR_INVALID_ARGUMENT;
    pam_junction_options d;
    pam_junction_options_init(&d);
    if (!o) o = &d;
    return make_handle(out, pam::make_junction(o->arc_vertices, o->loops_per_branch,
                                               o->branch_length, o->radius));
  });
}

pam_status pam_mesh_create_branch(pam_mesh** out, uint32_t rib_loops, uint32_t spines, double radius,
                                  double length) {
  const char* fn = "pam_mesh_create_branch";
  return guarded(fn, [&]() -> pam_status {
    PAM_REQUIRE(out, fn, "out is NULL");
    return make_handle(out, pam::make_branch(rib_loops, spines, radius, length));
  });
}

// --- reading ----------------------------------------------------------------

pam_status pam_mesh_get_counts(pam_counts* out, const pam_mesh* mesh) {
  const char* fn = "pam_mesh_get_counts";
  return guarded(fn, [&]() -> pam_status {
    PAM_REQUIRE(out, fn, "out is NULL");
    PAM_REQUIRE(mesh, fn, "mesh is NULL");
    const std::size_t size = out->struct_size == 0 ? sizeof(pam_counts) : out->struct_size;
    PAM_REQUIRE(size >= sizeof(pam_counts), fn, "out->struct_size is smaller than pam_counts");
    const pam::Mesh& m = mesh->mesh;
    const pam::Structure& st = m.structure();
    pam_counts c{};
    c.struct_size = sizeof(pam_counts);
    c.vertices = m.n_vertices();
    c.edges = m.n_edges();
    c.faces = m.n_faces();
    for (pam::FH f : m.poly().faces()) (m.poly().valence(f) == 3 ? c.triangles : c.quads)++;
    for (pam::EH e : m.poly().edges()) (m.is_rib(e) ? c.rib_edges : c.spine_edges)++;
    c.poles = st.poles.size();
    c.regions = st.region_kind.size();
    for (auto k : st.region_kind) (k == pam::RegionKind::Polar ? c.polar_regions : c.annular_regions)++;
    c.coregions = st.coregion_count;
    c.rib_loops = st.rib_loop_count;
    c.skeleton_nodes = st.skeleton.node_count();
    c.skeleton_arcs = st.skeleton.arcs.size();
    *out = c;
    return PAM_OK;
  });
}

#define PAM_MESH_REQUIRED(fn) PAM_REQUIRE(mesh, fn, "mesh is NULL")

pam_status pam_mesh_get_positions(double* out, size_t capacity, size_t* out_count,
                                  const pam_mesh* mesh) {
  const char* fn = "pam_mesh_get_positions";
  return guarded(fn, [&]() -> pam_status {
    PAM_MESH_REQUIRED(fn);
    const std::size_t n = mesh->mesh.n_vertices();
    // capacity counts vertices (3 doubles each)
    return fill_buffer(out, capacity, out_count, n, fn, [&](double* p) {
      const auto* pts = mesh->mesh.poly().points();
      for (std::size_t i = 0; i < n; ++i)
        for (int c = 0; c < 3; ++c) p[3 * i + c] = pts[i][c];
    });
  });
}

pam_status pam_mesh_get_faces(uint32_t* out_sizes, size_t face_capacity, uint32_t* out_indices,
                              size_t index_capacity, size_t* out_face_count,
                              size_t* out_index_count, const pam_mesh* mesh) {
  const char* fn = "pam_mesh_get_faces";
  return guarded(fn, [&]() -> pam_status {
    PAM_MESH_REQUIRED(fn);
    const pam::PolyMesh& m = mesh->mesh.poly();
    std::size_t nidx = 0;
    for (pam::FH f : m.faces()) nidx += m.valence(f);
    PAM_REQUIRE(out_face_count, fn, "out_face_count is NULL");
    PAM_REQUIRE(out_index_count, fn, "out_index_count is NULL");
    *out_face_count = m.n_faces();
    *out_index_count = nidx;
    if (out_sizes && face_capacity < m.n_faces())
      return fail(PAM_ERR_BUFFER_TOO_SMALL, std::string(fn) + ": sizes buffer holds " +
                                                std::to_string(face_capacity) + ", " +
                                                std::to_string(m.n_faces()) + " needed");
    if (out_indices && index_capacity < nidx)
      return fail(PAM_ERR_BUFFER_TOO_SMALL, std::string(fn) + ": index buffer holds " +
                                                std::to_string(index_capacity) + ", " +
                                                std::to_string(nidx) + " needed");
    std::size_t at = 0;
    for (pam::FH f : m.faces()) {
      std::uint32_t n = 0;
      for (pam::VH v : m.fv_range(f)) {
        if (out_indices) out_indices[at] = std::uint32_t(v.idx());
        ++at;
        ++n;
      }
      if (out_sizes) out_sizes[f.idx()] = n;
    }
    return PAM_OK;
  });
}

pam_status pam_mesh_get_edges(uint32_t* out_vertices, uint8_t* out_kinds, size_t capacity,
                              size_t* out_count, const pam_mesh* mesh) {
  const char* fn = "pam_mesh_get_edges";
  return guarded(fn, [&]() -> pam_status {
    PAM_MESH_REQUIRED(fn);
    const pam::PolyMesh& m = mesh->mesh.poly();
    const std::size_t n = m.n_edges();
    PAM_REQUIRE(out_count, fn, "out_count is NULL");
    *out_count = n;
    if ((out_vertices || out_kinds) && capacity < n)
      return fail(PAM_ERR_BUFFER_TOO_SMALL, std::string(fn) + ": buffers hold " +
                                                std::to_string(capacity) + " edges, " +
                                                std::to_string(n) + " needed");
    for (pam::EH e : m.edges()) {
      pam::HH h = m.halfedge_handle(e, 0);
      if (out_vertices) {
        out_vertices[2 * e.idx()] = std::uint32_t(m.from_vertex_handle(h).idx());
        out_vertices[2 * e.idx() + 1] = std::uint32_t(m.to_vertex_handle(h).idx());
      }
      if (out_kinds) out_kinds[e.idx()] = std::uint8_t(mesh->mesh.kind(e));
    }
    return PAM_OK;
  });
}

pam_status pam_mesh_get_edge_kind(pam_edge_kind* out, const pam_mesh* mesh, uint32_t edge) {
  const char* fn = "pam_mesh_get_edge_kind";
  return guarded(fn, [&]() -> pam_status {
    PAM_REQUIRE(out, fn, "out is NULL");
    PAM_MESH_REQUIRED(fn);
    if (edge >= mesh->mesh.n_edges())
      return fail(PAM_ERR_OUT_OF_RANGE, std::string(fn) + ": edge " + std::to_string(edge) +
                                            " out of range (" +
                                            std::to_string(mesh->mesh.n_edges()) + " edges)");
    *out = mesh->mesh.is_rib(pam::EH(int(edge))) ? PAM_EDGE_RIB : PAM_EDGE_SPINE;
    return PAM_OK;
  });
}

pam_status pam_mesh_find_edge(uint32_t* out, const pam_mesh* mesh, uint32_t a, uint32_t b) {
  const char* fn = "pam_mesh_find_edge";
  return guarded(fn, [&]() -> pam_status {
    PAM_REQUIRE(out, fn, "out is NULL");
    PAM_MESH_REQUIRED(fn);
    if (const pam_status st = check_vertices(fn, mesh, {a, b}); st != PAM_OK) return st;
    pam::HH h = mesh->mesh.poly().find_halfedge(pam::VH(int(a)), pam::VH(int(b)));
    if (!h.is_valid())
      return fail(PAM_ERR_OUT_OF_RANGE, std::string(fn) + ": vertices " + std::to_string(a) +
                                            " and " + std::to_string(b) + " are not adjacent");
    *out = std::uint32_t(mesh->mesh.poly().edge_handle(h).idx());
    return PAM_OK;
  });
}

pam_status pam_mesh_get_poles(uint32_t* out, size_t capacity, size_t* out_count,
                              const pam_mesh* mesh) {
  const char* fn = "pam_mesh_get_poles";
  return guarded(fn, [&]() -> pam_status {
    PAM_MESH_REQUIRED(fn);
    return copy_array(out, capacity, out_count, mesh->mesh.structure().poles, fn);
  });
}

pam_status pam_mesh_get_face_regions(uint32_t* out, size_t capacity, size_t* out_count,
                                     const pam_mesh* mesh) {
  const char* fn = "pam_mesh_get_face_regions";
  return guarded(fn, [&]() -> pam_status {
    PAM_MESH_REQUIRED(fn);
    return copy_array(out, capacity, out_count, mesh->mesh.structure().face_region, fn);
  });
}

pam_status pam_mesh_get_region_kinds(uint8_t* out, size_t capacity, size_t* out_count,
                                     const pam_mesh* mesh) {
  const char* fn = "pam_mesh_get_region_kinds";
  return guarded(fn, [&]() -> pam_status {
    PAM_MESH_REQUIRED(fn);
    return copy_array(out, capacity, out_count, mesh->mesh.structure().region_kind, fn);
  });
}

pam_status pam_mesh_get_face_coregions(uint32_t* out, size_t capacity, size_t* out_count,
                                       const pam_mesh* mesh) {
  const char* fn = "pam_mesh_get_face_coregions";
  return guarded(fn, [&]() -> pam_status {
    PAM_MESH_REQUIRED(fn);
    return copy_array(out, capacity, out_count, mesh->mesh.structure().face_coregion, fn);
  });
}

pam_status pam_mesh_get_edge_rib_loops(int32_t* out, size_t capacity, size_t* out_count,
                                       const pam_mesh* mesh) {
  const char* fn = "pam_mesh_get_edge_rib_loops";
  return guarded(fn, [&]() -> pam_status {
    PAM_MESH_REQUIRED(fn);
    return copy_array(out, capacity, out_count, mesh->mesh.structure().edge_rib_loop, fn);
  });
}

// --- validation ---------------------------------------------------------------

pam_status pam_mesh_validate(pam_violation* violation, const pam_mesh* mesh,
                             const pam_validate_options* options) {
  const char* fn = "pam_mesh_validate";
  return guarded(fn, [&]() -> pam_status {
    PAM_MESH_REQUIRED(fn);
    // Callers built against an older header pass a shorter struct: read
    // the fields it has.
    const std::size_t v0 = offsetof(pam_validate_options, check_positions) + sizeof(int);
    if (!options_ok(options, v0, fn, "options")) return PAM_ERR_INVALID_ARGUMENT;
    pam::ValidateOptions vo;
    if (options) {
      vo.check_positions = options->check_positions != 0;
      if (options->struct_size >= offsetof(pam_validate_options, allow_rib_boundaries) + sizeof(int))
        vo.allow_rib_boundaries = options->allow_rib_boundaries != 0;
    }
    pam::Violation v = pam::validate(mesh->mesh, vo);
    if (!v) return PAM_OK;
    fill_violation(violation, v);
    return fail(PAM_ERR_NOT_PAM, std::string(fn) + ": " + pam::rule_name(v.rule) + ": " + v.message);
  });
}

// --- skeleton -----------------------------------------------------------------

pam_status pam_skeleton_get_nodes(double* out_positions, uint8_t* out_kinds, size_t capacity,
                                  size_t* out_count, const pam_mesh* mesh) {
  const char* fn = "pam_skeleton_get_nodes";
  return guarded(fn, [&]() -> pam_status {
    PAM_MESH_REQUIRED(fn);
    const pam::Skeleton& s = mesh->mesh.structure().skeleton;
    const std::size_t n = s.node_count();
    PAM_REQUIRE(out_count, fn, "out_count is NULL");
    *out_count = n;
    if ((out_positions || out_kinds) && capacity < n)
      return fail(PAM_ERR_BUFFER_TOO_SMALL, std::string(fn) + ": buffers hold " +
                                                std::to_string(capacity) + " nodes, " +
                                                std::to_string(n) + " needed");
    if (out_positions) {
      auto pos = mesh->mesh.node_positions();
      for (std::size_t i = 0; i < n; ++i)
        for (int c = 0; c < 3; ++c) out_positions[3 * i + c] = pos[i][c];
    }
    if (out_kinds)
      for (std::size_t i = 0; i < n; ++i) out_kinds[i] = std::uint8_t(s.node_kind[i]);
    return PAM_OK;
  });
}

pam_status pam_skeleton_get_arcs(uint32_t* out, size_t capacity, size_t* out_count,
                                 const pam_mesh* mesh) {
  const char* fn = "pam_skeleton_get_arcs";
  return guarded(fn, [&]() -> pam_status {
    PAM_MESH_REQUIRED(fn);
    const auto& arcs = mesh->mesh.structure().skeleton.arcs;
    return fill_buffer(out, capacity, out_count, arcs.size(), fn, [&](uint32_t* p) {
      for (std::size_t i = 0; i < arcs.size(); ++i) {
        p[2 * i] = arcs[i][0];
        p[2 * i + 1] = arcs[i][1];
      }
    });
  });
}

pam_status pam_skeleton_get_vertex_nodes(uint32_t* out, size_t capacity, size_t* out_count,
                                         const pam_mesh* mesh) {
  const char* fn = "pam_skeleton_get_vertex_nodes";
  return guarded(fn, [&]() -> pam_status {
    PAM_MESH_REQUIRED(fn);
    return copy_array(out, capacity, out_count, mesh->mesh.structure().skeleton.vertex_node, fn);
  });
}

pam_status pam_skeleton_get_adjacent_loops(uint32_t* out, size_t capacity, size_t* out_count,
                                           const pam_mesh* mesh, uint32_t loop) {
  const char* fn = "pam_skeleton_get_adjacent_loops";
  return guarded(fn, [&]() -> pam_status {
    PAM_MESH_REQUIRED(fn);
    if (loop >= mesh->mesh.structure().rib_loop_count)
      return fail(PAM_ERR_OUT_OF_RANGE, std::string(fn) + ": rib loop " + std::to_string(loop) +
                                            " out of range (" +
                                            std::to_string(mesh->mesh.structure().rib_loop_count) + " loops)");
    return copy_array(out, capacity, out_count, pam::adjacent_loops(mesh->mesh, loop), fn);
  });
}

pam_status pam_skeleton_get_branch(uint32_t* out_nodes, size_t node_capacity, uint32_t* out_faces,
                                   size_t face_capacity, uint32_t* out_vertices,
                                   size_t vertex_capacity, size_t* out_node_count,
                                   size_t* out_face_count, size_t* out_vertex_count,
                                   const pam_mesh* mesh, uint32_t a, uint32_t b) {
  const char* fn = "pam_skeleton_get_branch";
  return guarded(fn, [&]() -> pam_status {
    PAM_MESH_REQUIRED(fn);
    PAM_REQUIRE(out_node_count && out_face_count && out_vertex_count, fn, "a count out-pointer is NULL");
    if (const pam_status st = check_vertices(fn, mesh, {a, b}); st != PAM_OK) return st;
    const pam::HH h = mesh->mesh.poly().find_halfedge(pam::VH(int(a)), pam::VH(int(b)));
    if (!h.is_valid())
      return fail(PAM_ERR_OUT_OF_RANGE, std::string(fn) + ": vertices " + std::to_string(a) + " and " +
                                            std::to_string(b) + " are not adjacent");
    const pam::Branch br = pam::branch_on_side(mesh->mesh, h);
    *out_node_count = br.nodes.size();
    *out_face_count = br.faces.size();
    *out_vertex_count = br.vertices.size();
    if ((out_nodes && node_capacity < br.nodes.size()) || (out_faces && face_capacity < br.faces.size()) ||
        (out_vertices && vertex_capacity < br.vertices.size()))
      return fail(PAM_ERR_BUFFER_TOO_SMALL, std::string(fn) + ": a buffer is too small (" +
                                                std::to_string(br.nodes.size()) + " nodes, " +
                                                std::to_string(br.faces.size()) + " faces, " +
                                                std::to_string(br.vertices.size()) + " vertices needed)");
    if (out_nodes) std::copy(br.nodes.begin(), br.nodes.end(), out_nodes);
    if (out_faces) std::copy(br.faces.begin(), br.faces.end(), out_faces);
    if (out_vertices) std::copy(br.vertices.begin(), br.vertices.end(), out_vertices);
    return PAM_OK;
  });
}

pam_status pam_skeleton_get_spine_chain(uint32_t* out, size_t capacity, size_t* out_count,
                                        const pam_mesh* mesh, uint32_t vertex, uint32_t loop) {
  const char* fn = "pam_skeleton_get_spine_chain";
  return guarded(fn, [&]() -> pam_status {
    PAM_MESH_REQUIRED(fn);
    if (vertex >= mesh->mesh.n_vertices())
      return fail(PAM_ERR_OUT_OF_RANGE, std::string(fn) + ": vertex " + std::to_string(vertex) + " out of range");
    if (loop >= mesh->mesh.structure().rib_loop_count)
      return fail(PAM_ERR_OUT_OF_RANGE, std::string(fn) + ": rib loop " + std::to_string(loop) + " out of range");
    try {
      const auto chain = pam::spine_chain(mesh->mesh, pam::VH(int(vertex)), loop);
      std::vector<std::uint32_t> ids;
      for (pam::VH v : chain) ids.push_back(std::uint32_t(v.idx()));
      return copy_array(out, capacity, out_count, ids, fn);
    } catch (const std::domain_error& e) {
      return fail(PAM_ERR_NOT_PAM, std::string(fn) + ": " + e.what());
    }
  });
}

pam_status pam_skeleton_find_nearest_loop(uint32_t* out_loop, const pam_mesh* mesh,
                                          const double point[3]) {
  const char* fn = "pam_skeleton_find_nearest_loop";
  return guarded(fn, [&]() -> pam_status {
    PAM_REQUIRE(out_loop, fn, "out_loop is NULL");
    PAM_MESH_REQUIRED(fn);
    PAM_REQUIRE(point, fn, "point is NULL");
    for (int c = 0; c < 3; ++c)
      if (!std::isfinite(point[c]))
        return fail(PAM_ERR_NON_FINITE, std::string(fn) + ": point[" + std::to_string(c) + "] is not finite");
    try {
      *out_loop = pam::nearest_loop(mesh->mesh, OpenMesh::Vec3d(point[0], point[1], point[2]));
      return PAM_OK;
    } catch (const std::domain_error& e) {
      return fail(PAM_ERR_NOT_PAM, std::string(fn) + ": " + e.what());
    }
  });
}

// --- editing ------------------------------------------------------------------

pam_status pam_mesh_set_positions(pam_mesh* mesh, const uint32_t* ids, size_t count,
                                  const double* positions) {
  const char* fn = "pam_mesh_set_positions";
  return guarded(fn, [&]() -> pam_status {
    PAM_MESH_REQUIRED(fn);
    PAM_REQUIRE(positions || count == 0, fn, "positions is NULL");
    const std::size_t nv = mesh->mesh.n_vertices();
    if (!ids && count != nv)
      return fail(PAM_ERR_INVALID_ARGUMENT, std::string(fn) + ": ids is NULL, so count must be the vertex count " +
                                                std::to_string(nv) + ", got " + std::to_string(count));
    // Check everything before touching the mesh (transaction).
    for (std::size_t i = 0; i < count; ++i) {
      if (ids && ids[i] >= nv)
        return fail(PAM_ERR_OUT_OF_RANGE, std::string(fn) + ": ids[" + std::to_string(i) + "] = " +
                                              std::to_string(ids[i]) + " out of range (" +
                                              std::to_string(nv) + " vertices)");
      for (int c = 0; c < 3; ++c)
        if (!std::isfinite(positions[3 * i + c]))
          return fail(PAM_ERR_NON_FINITE, std::string(fn) + ": positions[" + std::to_string(3 * i + c) +
                                              "] (vertex " + std::to_string(ids ? ids[i] : i) +
                                              ") is not finite");
    }
    if (count == 0) return PAM_OK;
    std::vector<std::uint32_t> id_list;
    if (ids) id_list.assign(ids, ids + count);
    mesh->journal.record_move(mesh->mesh, "set positions", std::move(id_list));
    for (std::size_t i = 0; i < count; ++i)
      mesh->mesh.set_point(pam::VH(int(ids ? ids[i] : i)),
                           OpenMesh::Vec3d(positions[3 * i], positions[3 * i + 1], positions[3 * i + 2]));
    return PAM_OK;
  });
}

pam_status pam_mesh_transform(pam_mesh* mesh, const double matrix[16]) {
  const char* fn = "pam_mesh_transform";
  return guarded(fn, [&]() -> pam_status {
    PAM_MESH_REQUIRED(fn);
    PAM_REQUIRE(matrix, fn, "matrix is NULL");
    for (int i = 0; i < 16; ++i)
      if (!std::isfinite(matrix[i]))
        return fail(PAM_ERR_NON_FINITE, std::string(fn) + ": matrix[" + std::to_string(i) + "] is not finite");
    PAM_REQUIRE(matrix[12] == 0 && matrix[13] == 0 && matrix[14] == 0 && matrix[15] == 1, fn,
                "the last row of an affine matrix must be 0 0 0 1");
    const double* A = matrix;
    const double det = A[0] * (A[5] * A[10] - A[6] * A[9]) - A[1] * (A[4] * A[10] - A[6] * A[8]) +
                       A[2] * (A[4] * A[9] - A[5] * A[8]);
    PAM_REQUIRE(std::abs(det) > 1e-300 && std::isfinite(det), fn, "the linear part is singular");
    const std::size_t nv = mesh->mesh.n_vertices();
    // Check the result is finite before recording anything.
    std::vector<OpenMesh::Vec3d> next(nv);
    const auto* p = mesh->mesh.poly().points();
    for (std::size_t i = 0; i < nv; ++i) {
      for (int r = 0; r < 3; ++r)
        next[i][r] = A[4 * r] * p[i][0] + A[4 * r + 1] * p[i][1] + A[4 * r + 2] * p[i][2] + A[4 * r + 3];
      if (!std::isfinite(next[i][0]) || !std::isfinite(next[i][1]) || !std::isfinite(next[i][2]))
        return fail(PAM_ERR_NON_FINITE, std::string(fn) + ": the transform overflows at vertex " + std::to_string(i));
    }
    mesh->journal.record_move(mesh->mesh, "transform", {});
    for (std::size_t i = 0; i < nv; ++i) mesh->mesh.set_point(pam::VH(int(i)), next[i]);
    return PAM_OK;
  });
}

pam_status pam_mesh_load(pam_mesh* mesh, pam_violation* violation, const char* path,
                         const pam_label_options* options) {
  const char* fn = "pam_mesh_load";
  return guarded(fn, [&]() -> pam_status {
    PAM_MESH_REQUIRED(fn);
    PAM_REQUIRE(path, fn, "path is NULL");
    if (!options_ok(options, sizeof(pam_label_options), fn, "options")) return PAM_ERR_INVALID_ARGUMENT;
    pam::Mesh loaded;
    try {
      loaded = pam::load_mesh(path, to_label_options(options));
    } catch (const pam::NotPamError& e) {
      fill_violation(violation, e.violation);
      throw;
    }
    mesh->journal.replace(mesh->mesh, std::move(loaded), std::string("load ") + path);
    return PAM_OK;
  });
}

// --- primitive operations ---------------------------------------------------------

}  // extern "C"

namespace {

template <class Op>
pam_status refine_call(const char* fn, uint32_t* out_first, size_t* out_count, pam_mesh* mesh,
                       uint32_t face, double t, Op&& op) {
  return guarded(fn, [&]() -> pam_status {
    PAM_MESH_REQUIRED(fn);
    if (face >= mesh->mesh.n_faces())
      return fail(PAM_ERR_OUT_OF_RANGE, std::string(fn) + ": face " + std::to_string(face) +
                                            " out of range (" + std::to_string(mesh->mesh.n_faces()) +
                                            " faces)");
    PAM_REQUIRE(std::isfinite(t) && t > 0 && t < 1, fn,
                "t must lie strictly between 0 and 1, got " + std::to_string(t));
    try {
      const std::size_t first = mesh->mesh.n_vertices();
      const std::size_t n = op(mesh->mesh, &mesh->journal, pam::FH(int(face)), t);
      if (out_first) *out_first = std::uint32_t(first);
      if (out_count) *out_count = n;
      return PAM_OK;
    } catch (const std::domain_error& e) {
      return fail(PAM_ERR_NOT_PAM, std::string(fn) + ": " + e.what());
    }
  });
}

template <class Op>
pam_status contract_call(const char* fn, pam_mesh* mesh, uint32_t face, Op&& op) {
  return guarded(fn, [&]() -> pam_status {
    PAM_MESH_REQUIRED(fn);
    if (face >= mesh->mesh.n_faces())
      return fail(PAM_ERR_OUT_OF_RANGE, std::string(fn) + ": face " + std::to_string(face) +
                                            " out of range (" + std::to_string(mesh->mesh.n_faces()) +
                                            " faces)");
    try {
      op(mesh->mesh, &mesh->journal, pam::FH(int(face)));
      return PAM_OK;
    } catch (const std::domain_error& e) {
      return fail(PAM_ERR_NOT_PAM, std::string(fn) + ": " + e.what());
    }
  });
}

}  // namespace

extern "C" {

pam_status pam_mesh_contract_region(pam_mesh* mesh, uint32_t face) {
  return contract_call("pam_mesh_contract_region", mesh, face,
                       [](pam::Mesh& m, pam::Journal* j, pam::FH f) { pam::contract_region(m, j, f); });
}

pam_status pam_mesh_contract_coregion(pam_mesh* mesh, uint32_t face) {
  return contract_call("pam_mesh_contract_coregion", mesh, face,
                       [](pam::Mesh& m, pam::Journal* j, pam::FH f) { pam::contract_coregion(m, j, f); });
}

pam_status pam_mesh_incise(uint32_t* out_first, pam_mesh* mesh, const uint32_t* path,
                           size_t path_count) {
  const char* fn = "pam_mesh_incise";
  return guarded(fn, [&]() -> pam_status {
    PAM_MESH_REQUIRED(fn);
    PAM_REQUIRE(path, fn, "path is NULL");
    PAM_REQUIRE(path_count >= 2, fn, "the path needs at least 2 vertices");
    std::vector<pam::VH> vs;
    for (std::size_t i = 0; i < path_count; ++i) {
      if (path[i] >= mesh->mesh.n_vertices())
        return fail(PAM_ERR_OUT_OF_RANGE, std::string(fn) + ": path[" + std::to_string(i) + "] = " +
                                              std::to_string(path[i]) + " out of range (" +
                                              std::to_string(mesh->mesh.n_vertices()) + " vertices)");
      vs.emplace_back(int(path[i]));
    }
    const std::size_t first = mesh->mesh.n_vertices();
    pam::incise(mesh->mesh, &mesh->journal, vs);
    if (out_first) *out_first = std::uint32_t(first);
    return PAM_OK;
  });
}

pam_status pam_mesh_get_boundary_loops(uint32_t* out_sizes, size_t loop_capacity,
                                       uint32_t* out_vertices, size_t vertex_capacity,
                                       size_t* out_loop_count, size_t* out_vertex_count,
                                       const pam_mesh* mesh) {
  const char* fn = "pam_mesh_get_boundary_loops";
  return guarded(fn, [&]() -> pam_status {
    PAM_MESH_REQUIRED(fn);
    PAM_REQUIRE(out_loop_count, fn, "out_loop_count is NULL");
    PAM_REQUIRE(out_vertex_count, fn, "out_vertex_count is NULL");
    const auto loops = pam::boundary_loops(mesh->mesh);
    std::size_t total = 0;
    for (const auto& l : loops) total += l.size();
    *out_loop_count = loops.size();
    *out_vertex_count = total;
    if (out_sizes && loop_capacity < loops.size())
      return fail(PAM_ERR_BUFFER_TOO_SMALL, std::string(fn) + ": sizes buffer holds " +
                                                std::to_string(loop_capacity) + ", " +
                                                std::to_string(loops.size()) + " needed");
    if (out_vertices && vertex_capacity < total)
      return fail(PAM_ERR_BUFFER_TOO_SMALL, std::string(fn) + ": vertex buffer holds " +
                                                std::to_string(vertex_capacity) + ", " +
                                                std::to_string(total) + " needed");
    std::size_t at = 0;
    for (std::size_t i = 0; i < loops.size(); ++i) {
      if (out_sizes) out_sizes[i] = std::uint32_t(loops[i].size());
      for (pam::HH h : loops[i]) {
        if (out_vertices) out_vertices[at] = std::uint32_t(mesh->mesh.poly().from_vertex_handle(h).idx());
        ++at;
      }
    }
    return PAM_OK;
  });
}

pam_status pam_mesh_cap_boundary(uint32_t* out_pole, pam_mesh* mesh, uint32_t a, uint32_t b,
                                 const double* position) {
  const char* fn = "pam_mesh_cap_boundary";
  return guarded(fn, [&]() -> pam_status {
    PAM_MESH_REQUIRED(fn);
    if (const pam_status st = check_vertices(fn, mesh, {a, b}); st != PAM_OK) return st;
    const pam::PolyMesh& m = mesh->mesh.poly();
    const pam::HH h = m.find_halfedge(pam::VH(int(a)), pam::VH(int(b)));
    PAM_REQUIRE(h.is_valid() && m.is_boundary(h), fn,
                "vertices " + std::to_string(a) + " -> " + std::to_string(b) +
                    " are not a boundary edge in the loop's direction");
    std::optional<OpenMesh::Vec3d> p;
    if (position) {
      for (int c = 0; c < 3; ++c)
        if (!std::isfinite(position[c]))
          return fail(PAM_ERR_NON_FINITE, std::string(fn) + ": position[" + std::to_string(c) + "] is not finite");
      p = OpenMesh::Vec3d(position[0], position[1], position[2]);
    }
    const pam::VH pole = pam::cap_boundary(mesh->mesh, &mesh->journal, h, p);
    if (out_pole) *out_pole = std::uint32_t(pole.idx());
    return PAM_OK;
  });
}

pam_status pam_mesh_attach_feature(pam_mesh* mesh, uint32_t a, uint32_t b, const pam_mesh* feature,
                                   int32_t rotation) {
  const char* fn = "pam_mesh_attach_feature";
  return guarded(fn, [&]() -> pam_status {
    PAM_MESH_REQUIRED(fn);
    PAM_REQUIRE(feature, fn, "feature is NULL");
    PAM_REQUIRE(feature != mesh, fn, "a mesh cannot be attached to itself");
    if (const pam_status st = check_vertices(fn, mesh, {a, b}); st != PAM_OK) return st;
    const pam::HH h = mesh->mesh.poly().find_halfedge(pam::VH(int(a)), pam::VH(int(b)));
    PAM_REQUIRE(h.is_valid() && mesh->mesh.poly().is_boundary(h), fn,
                "vertices " + std::to_string(a) + " -> " + std::to_string(b) +
                    " are not a boundary edge in the loop's direction");
    pam::attach_feature(mesh->mesh, &mesh->journal, h, feature->mesh, rotation);
    return PAM_OK;
  });
}

pam_status pam_mesh_stitch_boundaries(pam_mesh* mesh, uint32_t a1, uint32_t b1, uint32_t a2,
                                      uint32_t b2, int32_t rotation) {
  const char* fn = "pam_mesh_stitch_boundaries";
  return guarded(fn, [&]() -> pam_status {
    PAM_MESH_REQUIRED(fn);
    if (const pam_status st = check_vertices(fn, mesh, {a1, b1, a2, b2}); st != PAM_OK) return st;
    const pam::PolyMesh& m = mesh->mesh.poly();
    const pam::HH h1 = m.find_halfedge(pam::VH(int(a1)), pam::VH(int(b1)));
    const pam::HH h2 = m.find_halfedge(pam::VH(int(a2)), pam::VH(int(b2)));
    PAM_REQUIRE(h1.is_valid() && m.is_boundary(h1), fn, "a1 -> b1 is not a boundary edge in loop order");
    PAM_REQUIRE(h2.is_valid() && m.is_boundary(h2), fn, "a2 -> b2 is not a boundary edge in loop order");
    try {
      pam::stitch_boundaries(mesh->mesh, &mesh->journal, h1, h2, rotation);
      return PAM_OK;
    } catch (const std::domain_error& e) {
      return fail(PAM_ERR_NOT_PAM, std::string(fn) + ": " + e.what());
    }
  });
}

pam_status pam_mesh_split_component(pam_mesh** out_piece, pam_mesh* mesh, uint32_t face) {
  const char* fn = "pam_mesh_split_component";
  return guarded(fn, [&]() -> pam_status {
    PAM_REQUIRE(out_piece, fn, "out_piece is NULL");
    PAM_MESH_REQUIRED(fn);
    if (face >= mesh->mesh.n_faces())
      return fail(PAM_ERR_OUT_OF_RANGE, std::string(fn) + ": face " + std::to_string(face) + " out of range (" +
                                            std::to_string(mesh->mesh.n_faces()) + " faces)");
    // Allocate the handle first so nothing can fail after the mesh changed.
    auto holder = std::make_unique<pam_mesh>();
    pam::SplitResult r = pam::split_component(mesh->mesh, &mesh->journal, pam::FH(int(face)));
    holder->mesh = std::move(r.piece);
    *out_piece = holder.release();
    return PAM_OK;
  });
}

pam_status pam_mesh_remove_feature(uint32_t* out_pole, pam_mesh* mesh, uint32_t a, uint32_t b) {
  const char* fn = "pam_mesh_remove_feature";
  return guarded(fn, [&]() -> pam_status {
    PAM_MESH_REQUIRED(fn);
    if (const pam_status st = check_vertices(fn, mesh, {a, b}); st != PAM_OK) return st;
    const pam::HH h = mesh->mesh.poly().find_halfedge(pam::VH(int(a)), pam::VH(int(b)));
    PAM_REQUIRE(h.is_valid(), fn, "vertices " + std::to_string(a) + " and " + std::to_string(b) + " are not adjacent");
    try {
      const pam::RemoveFeatureResult r = pam::remove_feature(mesh->mesh, &mesh->journal, h);
      if (out_pole) *out_pole = r.pole.is_valid() ? std::uint32_t(r.pole.idx()) : UINT32_MAX;
      return PAM_OK;
    } catch (const std::domain_error& e) {
      return fail(PAM_ERR_NOT_PAM, std::string(fn) + ": " + e.what());
    }
  });
}

pam_status pam_mesh_refine_region(uint32_t* out_first, size_t* out_count, pam_mesh* mesh,
                                  uint32_t face, double t) {
  return refine_call("pam_mesh_refine_region", out_first, out_count, mesh, face, t,
                     [](pam::Mesh& m, pam::Journal* j, pam::FH f, double tt) {
                       return pam::refine_region(m, j, f, tt).new_vertices.size();
                     });
}

pam_status pam_mesh_refine_coregion(uint32_t* out_first, size_t* out_count, pam_mesh* mesh,
                                    uint32_t face, double t) {
  return refine_call("pam_mesh_refine_coregion", out_first, out_count, mesh, face, t,
                     [](pam::Mesh& m, pam::Journal* j, pam::FH f, double tt) {
                       return pam::refine_coregion(m, j, f, tt).new_vertices.size();
                     });
}

// --- scalar fields ---------------------------------------------------------------

}  // extern "C"

namespace {

// Positions as an n x 3 matrix; false (with the status set) if any is not finite.
pam_status field_positions(Eigen::MatrixX3d& out, const char* fn, const double* positions,
                           size_t vertex_count) {
  out.resize(Eigen::Index(vertex_count), 3);
  for (size_t v = 0; v < vertex_count; ++v)
    for (int c = 0; c < 3; ++c) {
      const double x = positions[3 * v + c];
      if (!std::isfinite(x))
        return fail(PAM_ERR_NON_FINITE, std::string(fn) + ": positions[" + std::to_string(3 * v + c) +
                                            "] (vertex " + std::to_string(v) + ") is not finite");
      out(Eigen::Index(v), c) = x;
    }
  return PAM_OK;
}

// Triangle arrays into a TriangleMesh; indices are checked here so the
// message names the C argument.
pam_status triangle_input(pam::TriangleMesh& t, const char* fn, const double* positions, size_t vertex_count,
                          const uint32_t* triangles, size_t triangle_count) {
  PAM_REQUIRE(positions || vertex_count == 0, fn, "positions is NULL");
  PAM_REQUIRE(triangles || triangle_count == 0, fn, "triangles is NULL");
  PAM_REQUIRE(vertex_count < (size_t(1) << 31) && triangle_count < (size_t(1) << 31), fn, "mesh too large");
  if (const pam_status st = field_positions(t.positions, fn, positions, vertex_count); st != PAM_OK) return st;
  t.triangles.resize(Eigen::Index(triangle_count), 3);
  for (size_t i = 0; i < triangle_count; ++i)
    for (int c = 0; c < 3; ++c) {
      const uint32_t v = triangles[3 * i + c];
      if (v >= vertex_count)
        return fail(PAM_ERR_INVALID_ARGUMENT, std::string(fn) + ": triangle " + std::to_string(i) + " uses vertex " +
                                                  std::to_string(v) + " of " + std::to_string(vertex_count));
      t.triangles(Eigen::Index(i), c) = int(v);
    }
  return PAM_OK;
}

}  // namespace

extern "C" {

pam_status pam_field_harmonic(double* out, size_t capacity, size_t* out_count, const double* positions,
                              size_t vertex_count, const uint32_t* triangles, size_t triangle_count,
                              const uint32_t* constraint_vertices, const double* constraint_values,
                              size_t constraint_count) {
  const char* fn = "pam_field_harmonic";
  return guarded(fn, [&]() -> pam_status {
    PAM_REQUIRE(out_count, fn, "out_count is NULL");
    PAM_REQUIRE(positions || vertex_count == 0, fn, "positions is NULL");
    PAM_REQUIRE(triangles || triangle_count == 0, fn, "triangles is NULL");
    PAM_REQUIRE((constraint_vertices && constraint_values) || constraint_count == 0, fn,
                "constraint arrays are NULL");
    *out_count = vertex_count;
    if (!out) return PAM_OK;
    if (capacity < vertex_count)
      return fail(PAM_ERR_BUFFER_TOO_SMALL, std::string(fn) + ": buffer holds " + std::to_string(capacity) +
                                                " values, " + std::to_string(vertex_count) + " needed");
    pam::TriangleMesh t;
    if (const pam_status st = triangle_input(t, fn, positions, vertex_count, triangles, triangle_count); st != PAM_OK)
      return st;
    pam::FieldConstraints c;
    for (size_t i = 0; i < constraint_count; ++i) {
      if (!std::isfinite(constraint_values[i]))
        return fail(PAM_ERR_NON_FINITE, std::string(fn) + ": constraint_values[" + std::to_string(i) + "] is not finite");
      c.vertices.emplace_back(constraint_vertices[i], constraint_values[i]);
    }
    const Eigen::VectorXd f = pam::harmonic_field(t, c);
    std::copy(f.data(), f.data() + f.size(), out);
    return PAM_OK;
  });
}

pam_status pam_field_coordinate(double* out, size_t capacity, size_t* out_count, const double* positions,
                                size_t vertex_count, const double axis[3]) {
  const char* fn = "pam_field_coordinate";
  return guarded(fn, [&]() -> pam_status {
    PAM_REQUIRE(out_count, fn, "out_count is NULL");
    PAM_REQUIRE(positions || vertex_count == 0, fn, "positions is NULL");
    PAM_REQUIRE(axis, fn, "axis is NULL");
    *out_count = vertex_count;
    if (!out) return PAM_OK;
    if (capacity < vertex_count)
      return fail(PAM_ERR_BUFFER_TOO_SMALL, std::string(fn) + ": buffer holds " + std::to_string(capacity) +
                                                " values, " + std::to_string(vertex_count) + " needed");
    for (int k = 0; k < 3; ++k)
      if (!std::isfinite(axis[k]))
        return fail(PAM_ERR_NON_FINITE, std::string(fn) + ": axis[" + std::to_string(k) + "] is not finite");
    pam::TriangleMesh t;
    if (const pam_status st = field_positions(t.positions, fn, positions, vertex_count); st != PAM_OK) return st;
    const Eigen::VectorXd f = pam::coordinate_field(t, Eigen::Vector3d(axis[0], axis[1], axis[2]));
    std::copy(f.data(), f.data() + f.size(), out);
    return PAM_OK;
  });
}

// --- files --------------------------------------------------------------------

pam_status pam_mesh_save(const pam_mesh* mesh, const char* path) {
  const char* fn = "pam_mesh_save";
  return guarded(fn, [&]() -> pam_status {
    PAM_MESH_REQUIRED(fn);
    PAM_REQUIRE(path, fn, "path is NULL");
    pam::save_mesh(mesh->mesh, path);
    return PAM_OK;
  });
}

pam_status pam_mesh_export_gltf(const pam_mesh* mesh, const char* path,
                                const pam_gltf_options* options) {
  const char* fn = "pam_mesh_export_gltf";
  return guarded(fn, [&]() -> pam_status {
    PAM_MESH_REQUIRED(fn);
    PAM_REQUIRE(path, fn, "path is NULL");
    // Callers built against the header before `rig` pass a shorter struct.
    if (!options_ok(options, offsetof(pam_gltf_options, rig), fn, "options")) return PAM_ERR_INVALID_ARGUMENT;
    pam::GltfOptions go;
    pam::GltfSkin skin;
    if (options) {
      go.region_colors = options->region_colors != 0;
      PAM_REQUIRE(options->binary >= -1 && options->binary <= 1, fn, "options->binary must be -1, 0 or 1");
      go.binary = options->binary;
      const pam_rig* rig =
          options->struct_size >= offsetof(pam_gltf_options, rig) + sizeof(options->rig) ? options->rig : nullptr;
      if (rig) {
        // Checked here, before anything is written, so the message names
        // the arguments rather than the exporter's arrays.
        const std::size_t nv = mesh->mesh.n_vertices(), rv = rig->weights.joints.size();
        PAM_REQUIRE(rv == nv, fn,
                    "options->rig was made for " + std::to_string(rv) + " vertices, but the mesh has " +
                        std::to_string(nv) + "; make the rig from this mesh (pam_rig_create)");
        const std::size_t nj = rig->skeleton.joint_node.size();
        PAM_REQUIRE(nj <= 65535, fn,
                    "options->rig has " + std::to_string(nj) + " joints; glTF's JOINTS_0 holds at most 65535");
        for (std::uint32_t node : rig->skeleton.joint_node) skin.joint_position.push_back(rig->hierarchy.position[node]);
        skin.parent = rig->skeleton.parent;
        skin.joints = rig->weights.joints;
        skin.weights = rig->weights.weights;
        go.skin = &skin;
      }
    }
    pam::export_gltf(mesh->mesh, path, go);
    return PAM_OK;
  });
}

// --- journal ------------------------------------------------------------------

pam_status pam_journal_undo(pam_mesh* mesh) {
  const char* fn = "pam_journal_undo";
  return guarded(fn, [&]() -> pam_status {
    PAM_MESH_REQUIRED(fn);
    if (mesh->journal.group_depth() > 0)
      return fail(PAM_ERR_GROUP_STATE, std::string(fn) + ": a journal group is open; end it first");
    if (!mesh->journal.undo(mesh->mesh))
      return fail(PAM_ERR_NOTHING_TO_UNDO, std::string(fn) + ": the journal has nothing to undo");
    return PAM_OK;
  });
}

pam_status pam_journal_redo(pam_mesh* mesh) {
  const char* fn = "pam_journal_redo";
  return guarded(fn, [&]() -> pam_status {
    PAM_MESH_REQUIRED(fn);
    if (mesh->journal.group_depth() > 0)
      return fail(PAM_ERR_GROUP_STATE, std::string(fn) + ": a journal group is open; end it first");
    if (!mesh->journal.redo(mesh->mesh))
      return fail(PAM_ERR_NOTHING_TO_REDO, std::string(fn) + ": the journal has nothing to redo");
    return PAM_OK;
  });
}

pam_status pam_journal_begin_group(pam_mesh* mesh, const char* name) {
  const char* fn = "pam_journal_begin_group";
  return guarded(fn, [&]() -> pam_status {
    PAM_MESH_REQUIRED(fn);
    mesh->journal.begin_group(name ? name : "group");
    return PAM_OK;
  });
}

pam_status pam_journal_end_group(pam_mesh* mesh) {
  const char* fn = "pam_journal_end_group";
  return guarded(fn, [&]() -> pam_status {
    PAM_MESH_REQUIRED(fn);
    if (mesh->journal.group_depth() == 0)
      return fail(PAM_ERR_GROUP_STATE, std::string(fn) + ": no journal group is open");
    mesh->journal.end_group();
    return PAM_OK;
  });
}

pam_status pam_journal_get_info(pam_journal_info* out, const pam_mesh* mesh) {
  const char* fn = "pam_journal_get_info";
  return guarded(fn, [&]() -> pam_status {
    PAM_REQUIRE(out, fn, "out is NULL");
    PAM_MESH_REQUIRED(fn);
    const std::size_t size = out->struct_size == 0 ? sizeof(pam_journal_info) : out->struct_size;
    PAM_REQUIRE(size >= sizeof(pam_journal_info), fn, "out->struct_size is smaller than pam_journal_info");
    const pam::Journal& j = mesh->journal;
    *out = {sizeof(pam_journal_info), j.undo_count(), j.redo_count(), j.bytes(), j.budget(), j.group_depth()};
    return PAM_OK;
  });
}

pam_status pam_journal_set_budget(pam_mesh* mesh, size_t bytes) {
  const char* fn = "pam_journal_set_budget";
  return guarded(fn, [&]() -> pam_status {
    PAM_MESH_REQUIRED(fn);
    mesh->journal.set_budget(bytes);
    return PAM_OK;
  });
}

pam_status pam_journal_clear(pam_mesh* mesh) {
  const char* fn = "pam_journal_clear";
  return guarded(fn, [&]() -> pam_status {
    PAM_MESH_REQUIRED(fn);
    if (mesh->journal.group_depth() > 0)
      return fail(PAM_ERR_GROUP_STATE, std::string(fn) + ": a journal group is open; end it first");
    mesh->journal.clear();
    return PAM_OK;
  });
}

pam_status pam_journal_get_undo_name(char* out, size_t capacity, size_t* out_length,
                                     const pam_mesh* mesh) {
  const char* fn = "pam_journal_get_undo_name";
  return guarded(fn, [&]() -> pam_status {
    PAM_MESH_REQUIRED(fn);
    PAM_REQUIRE(out_length, fn, "out_length is NULL");
    const std::string* name = mesh->journal.undo_name();
    if (!name) return fail(PAM_ERR_NOTHING_TO_UNDO, std::string(fn) + ": the journal has nothing to undo");
    *out_length = name->size();
    if (!out) return PAM_OK;
    if (capacity < name->size() + 1)
      return fail(PAM_ERR_BUFFER_TOO_SMALL, std::string(fn) + ": buffer holds " + std::to_string(capacity) +
                                                " bytes, " + std::to_string(name->size() + 1) + " needed");
    std::memcpy(out, name->c_str(), name->size() + 1);
    return PAM_OK;
  });
}

}  // extern "C"

// --- Triangle mesh -> PAM conversion (§4) -----------------------------------

namespace {


// The field the options ask for (checks the mesh first, so bad input is
// named as such rather than as a field problem).
Eigen::VectorXd convert_field(const pam::TriangleMesh& t, const pam::TriangleTopology& topo, const pam_convert_options& o) {
  // A caller may store any integer in the enum field: read its bytes, since
  // loading an out-of-range value as the enum type is undefined in C++.
  std::underlying_type_t<pam_field_kind> raw;
  static_assert(sizeof raw == sizeof o.field);
  std::memcpy(&raw, &o.field, sizeof raw);
  switch (raw) {
    case PAM_FIELD_AUTOMATIC: {
      pam::AutoConstraintOptions ao;
      if (o.persistence > 0) ao.persistence = o.persistence;
      return pam::harmonic_field(t, pam::automatic_constraints(pam::find_protrusions(t, topo, ao)));
    }
    case PAM_FIELD_HARMONIC: {
      if (o.constraint_count > 0 && (!o.constraint_vertices || !o.constraint_values))
        throw pam::ConvertError(pam::ConvertErrorKind::InvalidArgument, "constraint arrays are NULL");
      pam::FieldConstraints c;
      for (size_t i = 0; i < o.constraint_count; ++i) {
        if (!std::isfinite(o.constraint_values[i]))
          throw pam::ConvertError(pam::ConvertErrorKind::NonFinite,
                                  "constraint_values[" + std::to_string(i) + "] is not finite");
        c.vertices.emplace_back(o.constraint_vertices[i], o.constraint_values[i]);
      }
      return pam::harmonic_field(t, c);
    }
    case PAM_FIELD_COORDINATE:
      return pam::coordinate_field(t, Eigen::Vector3d(o.axis[0], o.axis[1], o.axis[2]));
    case PAM_FIELD_GIVEN: {
      if (!o.field_values)
        throw pam::ConvertError(pam::ConvertErrorKind::InvalidArgument, "field_values is NULL for PAM_FIELD_GIVEN");
      if (o.field_value_count != 0 && o.field_value_count != std::size_t(t.positions.rows()))
        throw pam::ConvertError(pam::ConvertErrorKind::InvalidArgument,
                                "field_value_count is " + std::to_string(o.field_value_count) + " for " +
                                    std::to_string(t.positions.rows()) + " vertices");
      Eigen::VectorXd f(t.positions.rows());
      for (Eigen::Index v = 0; v < f.size(); ++v) f[v] = o.field_values[v];
      return f;
    }
  }
  throw pam::ConvertError(pam::ConvertErrorKind::InvalidArgument,
                          "options->field is " + std::to_string(raw) + ", not a pam_field_kind");
}

// Converts `source` and keeps it with the result (pam_mesh_set_source).
pam_status run_conversion(pam_mesh** out, pam_convert_report* report,
                          std::shared_ptr<const pam::TriangleMesh> source, const pam_convert_options* options,
                          const char* fn) {
  const pam::TriangleMesh& t = *source;
  pam_convert_options o;
  pam_convert_options_init(&o);
  if (options) {
    if (!options_ok(options, sizeof(pam_convert_options), fn, "options")) return PAM_ERR_INVALID_ARGUMENT;
    o = *options;
  }
  if (report) PAM_REQUIRE(report->struct_size >= sizeof(pam_convert_report), fn,
                          "report->struct_size is smaller than pam_convert_report");
  PAM_REQUIRE(o.slices >= 2 && o.slices <= 100000, fn, "slices must be between 2 and 100000");
  PAM_REQUIRE(std::isfinite(o.target_edge) && o.target_edge >= 0, fn, "target_edge must be finite and >= 0");
  PAM_REQUIRE(std::isfinite(o.fit_tolerance) && o.fit_tolerance >= 0, fn, "fit_tolerance must be finite and >= 0");
  PAM_REQUIRE(o.fit_rounds <= 64, fn, "fit_rounds must be at most 64");
  auto cancel = [&](pam::ConvertStage stage, double fraction) {
    return !o.progress || o.progress(pam_convert_stage(int(stage)), fraction, o.progress_user) == 0;
  };
  if (!cancel(pam::ConvertStage::Field, 0)) return fail(PAM_ERR_CANCELLED, std::string(fn) + ": cancelled");
  const auto t0 = std::chrono::steady_clock::now();
  const pam::TriangleTopology topo = pam::analyse_triangles(t);
  const Eigen::VectorXd f = convert_field(t, topo, o);
  const double field_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!cancel(pam::ConvertStage::Field, 1)) return fail(PAM_ERR_CANCELLED, std::string(fn) + ": cancelled");
  pam::ConvertOptions co;
  co.slices = o.slices;
  co.target_edge = o.target_edge;
  co.zero_level_samples = o.zero_level_samples;
  co.adaptive_sampling = o.adaptive_sampling != 0;
  co.spacing = o.surface_spacing ? pam::LevelSpacing::Surface : pam::LevelSpacing::Field;
  co.fit_tolerance = o.fit_tolerance;
  co.fit_rounds = o.fit_rounds;
  co.report_distance = o.report_distance != 0;
  if (o.progress) co.progress = cancel;
  pam::ConvertResult r = pam::convert_to_pam(t, topo, f, co);
  if (report) {
    const pam::ConvertReport& x = r.report;
    const size_t size = report->struct_size;
    *report = pam_convert_report{size,  x.triangles_in,   x.components,   x.genus,     x.levels,
                                 x.inserted_levels, x.faces, x.quads, x.triangles, x.poles,
                                 x.regions, x.skeleton_nodes, x.diagonal, x.max_distance, x.rms_distance,
                                 field_seconds, x.seconds};
  }
  return make_handle(out, std::move(r.pam), std::move(source));
}

}  // namespace

extern "C" {

void pam_convert_options_init(pam_convert_options* o) {
  if (!o) return;
  *o = pam_convert_options{};
  o->struct_size = sizeof(*o);
  const pam::ConvertOptions d;
  o->slices = d.slices;
  o->adaptive_sampling = 1;
  o->surface_spacing = 1;
  o->fit_tolerance = d.fit_tolerance;
  o->fit_rounds = d.fit_rounds;
  o->report_distance = 1;
  o->field = PAM_FIELD_AUTOMATIC;
  o->axis[1] = 1;
  o->persistence = pam::AutoConstraintOptions{}.persistence;
}

pam_status pam_convert_run(pam_mesh** out, pam_convert_report* report, const double* positions, size_t vertex_count,
                           const uint32_t* triangles, size_t triangle_count, const pam_convert_options* options) {
  const char* fn = "pam_convert_run";
  return guarded(fn, [&]() -> pam_status {
    PAM_REQUIRE(out, fn, "out is NULL");
    auto t = std::make_shared<pam::TriangleMesh>();
    if (const pam_status st = triangle_input(*t, fn, positions, vertex_count, triangles, triangle_count); st != PAM_OK)
      return st;
    return run_conversion(out, report, std::move(t), options, fn);
  });
}

pam_status pam_convert_file(pam_mesh** out, pam_convert_report* report, const char* path,
                            const pam_convert_options* options) {
  const char* fn = "pam_convert_file";
  return guarded(fn, [&]() -> pam_status {
    PAM_REQUIRE(out, fn, "out is NULL");
    PAM_REQUIRE(path, fn, "path is NULL");
    PAM_REQUIRE(!options || options->struct_size < sizeof(pam_convert_options) || options->field != PAM_FIELD_GIVEN ||
                    options->field_value_count != 0,
                fn, "a given field needs field_value_count: the file's vertex count is not known in advance");
    auto t = std::make_shared<const pam::TriangleMesh>(pam::triangles_from_polygons(pam::read_polygons(path)));
    return run_conversion(out, report, std::move(t), options, fn);
  });
}

pam_status pam_convert_field(double* out, size_t capacity, size_t* out_count, const double* positions,
                             size_t vertex_count, const uint32_t* triangles, size_t triangle_count,
                             const pam_convert_options* options) {
  const char* fn = "pam_convert_field";
  return guarded(fn, [&]() -> pam_status {
    PAM_REQUIRE(out_count, fn, "out_count is NULL");
    pam_convert_options o;
    pam_convert_options_init(&o);
    if (options) {
      if (!options_ok(options, sizeof(pam_convert_options), fn, "options")) return PAM_ERR_INVALID_ARGUMENT;
      o = *options;
    }
    pam::TriangleMesh t;
    if (const pam_status st = triangle_input(t, fn, positions, vertex_count, triangles, triangle_count); st != PAM_OK)
      return st;
    if (!out) {  // a query: the input is checked, the field not solved
      pam::analyse_triangles(t);
      *out_count = vertex_count;
      return PAM_OK;
    }
    if (capacity < vertex_count) {
      *out_count = vertex_count;
      return fail(PAM_ERR_BUFFER_TOO_SMALL, std::string(fn) + ": buffer holds " + std::to_string(capacity) +
                                                " values, " + std::to_string(vertex_count) + " needed");
    }
    const Eigen::VectorXd f = convert_field(t, pam::analyse_triangles(t), o);
    for (Eigen::Index v = 0; v < f.size(); ++v)
      if (!std::isfinite(f[v]))
        return fail(PAM_ERR_NON_FINITE, std::string(fn) + ": field value " + std::to_string(v) + " is not finite");
    *out_count = vertex_count;
    std::copy(f.data(), f.data() + f.size(), out);
    return PAM_OK;
  });
}

pam_status pam_convert_auto_constraints(uint32_t* out_vertices, double* out_values, size_t capacity,
                                        size_t* out_count, const double* positions, size_t vertex_count,
                                        const uint32_t* triangles, size_t triangle_count, double persistence) {
  const char* fn = "pam_convert_auto_constraints";
  return guarded(fn, [&]() -> pam_status {
    PAM_REQUIRE(out_count, fn, "out_count is NULL");
    PAM_REQUIRE(std::isfinite(persistence), fn, "persistence is not finite");
    pam::TriangleMesh t;
    if (const pam_status st = triangle_input(t, fn, positions, vertex_count, triangles, triangle_count); st != PAM_OK)
      return st;
    pam::AutoConstraintOptions ao;
    if (persistence > 0) ao.persistence = persistence;
    const pam::FieldConstraints c =
        pam::automatic_constraints(pam::find_protrusions(t, pam::analyse_triangles(t), ao));
    *out_count = c.vertices.size();
    if (!out_vertices && !out_values) return PAM_OK;
    if (capacity < c.vertices.size())
      return fail(PAM_ERR_BUFFER_TOO_SMALL, std::string(fn) + ": buffers hold " + std::to_string(capacity) +
                                                " entries, " + std::to_string(c.vertices.size()) + " needed");
    for (size_t i = 0; i < c.vertices.size(); ++i) {
      if (out_vertices) out_vertices[i] = c.vertices[i].first;
      if (out_values) out_values[i] = c.vertices[i].second;
    }
    return PAM_OK;
  });
}

namespace {
// A triangle mesh into query-then-fill arrays. Capacities count elements
// (vertices, triangles), as everywhere in pam.h.
pam_status fill_triangle_arrays(const char* fn, const pam::TriangleMesh& t, double* out_positions,
                                size_t vertex_capacity, size_t* out_vertex_count, uint32_t* out_triangles,
                                size_t triangle_capacity, size_t* out_triangle_count) {
  const size_t nv = size_t(t.positions.rows()), nt = size_t(t.triangles.rows());
  *out_vertex_count = nv;
  *out_triangle_count = nt;
  if ((out_positions && vertex_capacity < nv) || (out_triangles && triangle_capacity < nt))
    return fail(PAM_ERR_BUFFER_TOO_SMALL, std::string(fn) + ": needs room for " + std::to_string(nv) +
                                              " vertices and " + std::to_string(nt) + " triangles");
  if (out_positions)
    for (size_t v = 0; v < nv; ++v)
      for (int c = 0; c < 3; ++c) out_positions[3 * v + c] = t.positions(Eigen::Index(v), c);
  if (out_triangles)
    for (size_t i = 0; i < nt; ++i)
      for (int c = 0; c < 3; ++c) out_triangles[3 * i + c] = uint32_t(t.triangles(Eigen::Index(i), c));
  return PAM_OK;
}
}  // namespace

pam_status pam_read_triangles(double* out_positions, size_t vertex_capacity, size_t* out_vertex_count,
                              uint32_t* out_triangles, size_t triangle_capacity, size_t* out_triangle_count,
                              const char* path) {
  const char* fn = "pam_read_triangles";
  return guarded(fn, [&]() -> pam_status {
    PAM_REQUIRE(path, fn, "path is NULL");
    PAM_REQUIRE(out_vertex_count && out_triangle_count, fn, "out_vertex_count or out_triangle_count is NULL");
    const pam::PolygonArrays polygons = pam::read_polygons(path);
    if (polygons.sizes.empty()) return fail(PAM_ERR_IO, std::string(fn) + ": '" + path + "' holds no faces");
    return fill_triangle_arrays(fn, pam::fan_triangulation(polygons), out_positions, vertex_capacity,
                                out_vertex_count, out_triangles, triangle_capacity, out_triangle_count);
  });
}

pam_status pam_example_creature(double* out_positions, size_t position_capacity, size_t* out_vertex_count,
                                uint32_t* out_triangles, size_t triangle_capacity, size_t* out_triangle_count,
                                double* out_tips, uint32_t legs, uint32_t resolution) {
  const char* fn = "pam_example_creature";
  return guarded(fn, [&]() -> pam_status {
    PAM_REQUIRE(out_vertex_count && out_triangle_count, fn, "out_vertex_count or out_triangle_count is NULL");
    PAM_REQUIRE(legs <= 8, fn, "legs must be at most 8");
    PAM_REQUIRE(resolution >= 24 && resolution <= 2000, fn, "resolution must be between 24 and 2000");
    pam::CreatureOptions co;
    co.legs = legs;
    co.resolution = resolution;
    const pam::TriangleMesh t = pam::make_creature(co);
    if (const pam_status st = fill_triangle_arrays(fn, t, out_positions, position_capacity, out_vertex_count,
                                                   out_triangles, triangle_capacity, out_triangle_count);
        st != PAM_OK)
      return st;
    if (out_tips) {
      const std::vector<Eigen::Vector3d> tips = pam::creature_tips(co);
      for (size_t i = 0; i < tips.size(); ++i)
        for (int c = 0; c < 3; ++c) out_tips[3 * i + c] = tips[i][c];
    }
    return PAM_OK;
  });
}

}  // extern "C"

// --- Auxiliary methods (§5) ------------------------------------------------------

extern "C" {

pam_status pam_mesh_subdivide_polar(pam_mesh* mesh, uint32_t levels) {
  const char* fn = "pam_mesh_subdivide_polar";
  return guarded(fn, [&]() -> pam_status {
    PAM_MESH_REQUIRED(fn);
    PAM_REQUIRE(levels >= 1 && levels <= 6, fn, "levels must be between 1 and 6");
    if (const pam::Violation v = pam::validate(mesh->mesh))
      return fail(PAM_ERR_NOT_PAM, std::string(fn) + ": polar subdivision needs a closed, valid PAM: " + v.message);
    pam::Mesh result = pam::polar_subdivide(mesh->mesh);
    for (uint32_t i = 1; i < levels; ++i) result = pam::polar_subdivide(result);
    mesh->journal.replace(mesh->mesh, std::move(result), "polar subdivision");
    return PAM_OK;
  });
}

void pam_simplify_options_init(pam_simplify_options* o) {
  if (!o) return;
  *o = pam_simplify_options{sizeof(pam_simplify_options), 0, UINT32_MAX, 1, 1};
}

pam_status pam_mesh_simplify(uint32_t* out_removed, pam_mesh* mesh, const pam_simplify_options* options) {
  const char* fn = "pam_mesh_simplify";
  return guarded(fn, [&]() -> pam_status {
    PAM_MESH_REQUIRED(fn);
    if (!options_ok(options, sizeof(pam_simplify_options), fn, "options")) return PAM_ERR_INVALID_ARGUMENT;
    pam_simplify_options o;
    pam_simplify_options_init(&o);
    if (options) o = *options;
    if (const pam::Violation v = pam::validate(mesh->mesh))
      return fail(PAM_ERR_NOT_PAM, std::string(fn) + ": simplification needs a closed, valid PAM: " + v.message);
    // On a copy, so the mesh is untouched unless everything succeeds.
    pam::Mesh work = mesh->mesh;
    pam::SimplifyOptions so;
    so.target_faces = o.target_faces;
    so.max_removals = o.max_removals;
    so.regions = o.regions != 0;
    so.coregions = o.coregions != 0;
    const pam::SimplifyResult r = pam::simplify(work, nullptr, so);
    if (out_removed) *out_removed = r.regions_removed + r.coregions_removed;
    mesh->journal.replace(mesh->mesh, std::move(work), "simplify");
    return PAM_OK;
  });
}

void pam_refit_options_init(pam_refit_options* o) {
  if (!o) return;
  const pam::RefitOptions d;
  *o = pam_refit_options{sizeof(pam_refit_options), d.iterations, d.step, d.keep_poles ? 1 : 0, d.fit_rounds};
}

pam_status pam_mesh_refit(pam_mesh* mesh, const double* positions, size_t vertex_count, const uint32_t* triangles,
                          size_t triangle_count, const pam_refit_options* options) {
  const char* fn = "pam_mesh_refit";
  return guarded(fn, [&]() -> pam_status {
    PAM_MESH_REQUIRED(fn);
    if (!options_ok(options, offsetof(pam_refit_options, fit_rounds), fn, "options")) return PAM_ERR_INVALID_ARGUMENT;
    pam_refit_options o;
    pam_refit_options_init(&o);
    if (options) std::memcpy(&o, options, std::min(options->struct_size, sizeof(o)));  // older callers: defaults after
    o.struct_size = sizeof(o);
    PAM_REQUIRE(o.iterations <= 10000, fn, "iterations must be at most 10000");
    PAM_REQUIRE(o.fit_rounds <= 10000, fn, "fit_rounds must be at most 10000");
    PAM_REQUIRE(o.step > 0 && o.step <= 1, fn, "step must be in (0, 1]");
    std::shared_ptr<const pam::TriangleMesh> source;
    pam::TriangleMesh given;
    if (vertex_count == 0 && triangle_count == 0) {
      // No source given (an empty one is never valid): the kept one, which
      // was checked when it was kept.
      if (!mesh->source)
        return fail(PAM_ERR_INVALID_ARGUMENT,
                    std::string(fn) + ": no source mesh kept; pass one or call pam_mesh_set_source");
      source = mesh->source;
    } else {
      if (const pam_status st = triangle_input(given, fn, positions, vertex_count, triangles, triangle_count);
          st != PAM_OK)
        return st;
      pam::analyse_triangles(given);  // closed, manifold, finite: named errors before any change
    }
    if (const pam::Violation v = pam::validate(mesh->mesh))
      return fail(PAM_ERR_NOT_PAM, std::string(fn) + ": refitting needs a valid PAM: " + v.message);
    pam::Mesh work = mesh->mesh;
    pam::refit(work, source ? *source : given, {o.iterations, o.step, o.keep_poles != 0, o.fit_rounds});
    std::vector<std::uint32_t> ids(mesh->mesh.n_vertices());
    for (std::uint32_t i = 0; i < ids.size(); ++i) ids[i] = i;
    mesh->journal.record_move(mesh->mesh, "refit", std::move(ids));
    for (std::uint32_t i = 0; i < mesh->mesh.n_vertices(); ++i)
      mesh->mesh.set_point(pam::VH(int(i)), work.point(pam::VH(int(i))));
    return PAM_OK;
  });
}

}  // extern "C"

// --- The kept source mesh ------------------------------------------------------

extern "C" {

pam_status pam_mesh_set_source(pam_mesh* mesh, const double* positions, size_t vertex_count,
                               const uint32_t* triangles, size_t triangle_count) {
  const char* fn = "pam_mesh_set_source";
  return guarded(fn, [&]() -> pam_status {
    PAM_MESH_REQUIRED(fn);
    if (vertex_count == 0 && triangle_count == 0) {
      mesh->source.reset();
      return PAM_OK;
    }
    auto t = std::make_shared<pam::TriangleMesh>();
    if (const pam_status st = triangle_input(*t, fn, positions, vertex_count, triangles, triangle_count); st != PAM_OK)
      return st;
    pam::analyse_triangles(*t);  // closed, manifold, finite, as pam_mesh_refit requires
    mesh->source = std::move(t);
    return PAM_OK;
  });
}

pam_status pam_mesh_get_source_counts(size_t* out_vertex_count, size_t* out_triangle_count, const pam_mesh* mesh) {
  const char* fn = "pam_mesh_get_source_counts";
  return guarded(fn, [&]() -> pam_status {
    PAM_MESH_REQUIRED(fn);
    const pam::TriangleMesh* t = mesh->source.get();
    if (out_vertex_count) *out_vertex_count = t ? std::size_t(t->positions.rows()) : 0;
    if (out_triangle_count) *out_triangle_count = t ? std::size_t(t->triangles.rows()) : 0;
    return PAM_OK;
  });
}

pam_status pam_mesh_get_source(double* out_positions, size_t vertex_capacity, uint32_t* out_triangles,
                               size_t triangle_capacity, const pam_mesh* mesh) {
  const char* fn = "pam_mesh_get_source";
  return guarded(fn, [&]() -> pam_status {
    PAM_MESH_REQUIRED(fn);
    const pam::TriangleMesh* t = mesh->source.get();
    if (!t) return PAM_OK;
    const std::size_t nv = std::size_t(t->positions.rows()), nt = std::size_t(t->triangles.rows());
    if ((out_positions && vertex_capacity < nv) || (out_triangles && triangle_capacity < nt))
      return fail(PAM_ERR_BUFFER_TOO_SMALL, std::string(fn) + ": needs room for " + std::to_string(nv) +
                                                " vertices and " + std::to_string(nt) + " triangles");
    if (out_positions)
      for (std::size_t v = 0; v < nv; ++v)
        for (int c = 0; c < 3; ++c) out_positions[3 * v + std::size_t(c)] = t->positions(Eigen::Index(v), c);
    if (out_triangles)
      for (std::size_t i = 0; i < nt; ++i)
        for (int c = 0; c < 3; ++c)
          out_triangles[3 * i + std::size_t(c)] = std::uint32_t(t->triangles(Eigen::Index(i), c));
    return PAM_OK;
  });
}

// --- Rig (§5) ----------------------------------------------------------------------

void pam_rig_options_init(pam_rig_options* o) {
  if (!o) return;
  *o = pam_rig_options{sizeof(pam_rig_options), PAM_RIG_ROOT_CENTRE, 164.0, 2};
}

pam_status pam_rig_create(pam_rig** out, const pam_mesh* mesh, const pam_rig_options* options) {
  const char* fn = "pam_rig_create";
  return guarded(fn, [&]() -> pam_status {
    PAM_REQUIRE(out, fn, "out is NULL");
    PAM_MESH_REQUIRED(fn);
    if (!options_ok(options, sizeof(pam_rig_options), fn, "options")) return PAM_ERR_INVALID_ARGUMENT;
    pam_rig_options o;
    pam_rig_options_init(&o);
    if (options) o = *options;
    PAM_REQUIRE(std::isfinite(o.straight_angle_degrees) && o.straight_angle_degrees > 0 &&
                    o.straight_angle_degrees <= 180,
                fn, "straight_angle_degrees must be in (0, 180], got " + std::to_string(o.straight_angle_degrees));
    const pam::Mesh& m = mesh->mesh;
    if (o.root_vertex != PAM_RIG_ROOT_CENTRE && o.root_vertex >= m.n_vertices())
      return fail(PAM_ERR_OUT_OF_RANGE, std::string(fn) + ": root_vertex " + std::to_string(o.root_vertex) +
                                            " out of range (" + std::to_string(m.n_vertices()) +
                                            " vertices; PAM_RIG_ROOT_CENTRE for the skeleton's centre)");
    if (const pam::Violation v = pam::validate(m))
      return fail(PAM_ERR_NOT_PAM, std::string(fn) + ": a rig needs a closed, valid PAM: " + v.message);
    auto rig = std::make_unique<pam_rig>();
    const std::uint32_t root = o.root_vertex == PAM_RIG_ROOT_CENTRE ? pam::skeleton_centre_vertex(m) : o.root_vertex;
    rig->hierarchy = pam::joint_hierarchy(m, root);
    rig->skeleton = pam::animation_skeleton(rig->hierarchy, o.straight_angle_degrees, o.branch_collapses);
    rig->weights = pam::skin_weights(m, rig->hierarchy, rig->skeleton);
    rig->rest = pam::flat_positions(m);
    *out = rig.release();
    return PAM_OK;
  });
}

void pam_rig_destroy(pam_rig* rig) { delete rig; }

#define PAM_RIG_REQUIRED(fn) PAM_REQUIRE(rig, fn, "rig is NULL")

pam_status pam_rig_get_counts(uint32_t* out_joint_count, uint32_t* out_vertex_count, const pam_rig* rig) {
  const char* fn = "pam_rig_get_counts";
  return guarded(fn, [&]() -> pam_status {
    PAM_RIG_REQUIRED(fn);
    if (out_joint_count) *out_joint_count = std::uint32_t(rig->skeleton.joint_node.size());
    if (out_vertex_count) *out_vertex_count = std::uint32_t(rig->weights.joints.size());
    return PAM_OK;
  });
}

pam_status pam_rig_get_joints(double* out_positions, int32_t* out_parents, uint32_t* out_nodes, size_t capacity,
                              const pam_rig* rig) {
  const char* fn = "pam_rig_get_joints";
  return guarded(fn, [&]() -> pam_status {
    PAM_RIG_REQUIRED(fn);
    const pam::AnimationSkeleton& A = rig->skeleton;
    const std::size_t nj = A.joint_node.size();
    if ((out_positions || out_parents || out_nodes) && capacity < nj)
      return fail(PAM_ERR_BUFFER_TOO_SMALL, std::string(fn) + ": buffers hold " + std::to_string(capacity) +
                                                " joints, " + std::to_string(nj) + " needed");
    for (std::size_t j = 0; j < nj; ++j) {
      if (out_positions)
        for (int c = 0; c < 3; ++c) out_positions[3 * j + std::size_t(c)] = rig->hierarchy.position[A.joint_node[j]][c];
      if (out_parents) out_parents[j] = A.parent[j];
      if (out_nodes) out_nodes[j] = A.joint_node[j];
    }
    return PAM_OK;
  });
}

pam_status pam_rig_get_weights(uint32_t* out_joints, double* out_weights, size_t capacity, const pam_rig* rig) {
  const char* fn = "pam_rig_get_weights";
  return guarded(fn, [&]() -> pam_status {
    PAM_RIG_REQUIRED(fn);
    const pam::SkinWeights& w = rig->weights;
    const std::size_t nv = w.joints.size();
    if ((out_joints || out_weights) && capacity < nv)
      return fail(PAM_ERR_BUFFER_TOO_SMALL, std::string(fn) + ": buffers hold " + std::to_string(capacity) +
                                                " vertices, " + std::to_string(nv) + " needed");
    for (std::size_t v = 0; v < nv; ++v)
      for (std::size_t k = 0; k < 4; ++k) {
        if (out_joints) out_joints[4 * v + k] = w.joints[v][k];
        if (out_weights) out_weights[4 * v + k] = w.weights[v][k];
      }
    return PAM_OK;
  });
}

pam_status pam_rig_pose(double* out_positions, size_t capacity, const pam_rig* rig, const double* rotations,
                        size_t joint_count) {
  const char* fn = "pam_rig_pose";
  return guarded(fn, [&]() -> pam_status {
    PAM_REQUIRE(out_positions, fn, "out_positions is NULL");
    PAM_RIG_REQUIRED(fn);
    PAM_REQUIRE(rotations, fn, "rotations is NULL");
    const std::size_t nj = rig->skeleton.joint_node.size(), nv = rig->weights.joints.size();
    PAM_REQUIRE(joint_count == nj, fn,
                "joint_count is " + std::to_string(joint_count) + ", the rig has " + std::to_string(nj) + " joints");
    if (capacity < nv)
      return fail(PAM_ERR_BUFFER_TOO_SMALL, std::string(fn) + ": buffer holds " + std::to_string(capacity) +
                                                " vertices, " + std::to_string(nv) + " needed");
    std::vector<Eigen::Quaterniond> q(nj);
    for (std::size_t j = 0; j < nj; ++j) {
      const double* r = rotations + 4 * j;
      double scale = 0;
      for (int c = 0; c < 4; ++c) {
        if (!std::isfinite(r[c]))
          return fail(PAM_ERR_NON_FINITE, std::string(fn) + ": rotations[" + std::to_string(4 * j + std::size_t(c)) +
                                              "] (joint " + std::to_string(j) + ") is not finite");
        scale = std::max(scale, std::abs(r[c]));
      }
      PAM_REQUIRE(scale > 0, fn, "the rotation of joint " + std::to_string(j) + " is the zero quaternion");
      // Scaled first so that the norm neither underflows nor overflows.
      q[j] = Eigen::Quaterniond(r[0] / scale, r[1] / scale, r[2] / scale, r[3] / scale).normalized();
    }
    const std::vector<Eigen::Isometry3d> T = pam::joint_transforms(rig->hierarchy, rig->skeleton, q);
    const pam::SkinWeights& w = rig->weights;
    // pose_vertices' blend, over the rest positions the rig keeps.
    for (std::size_t v = 0; v < nv; ++v) {
      const Eigen::Vector3d x(rig->rest[3 * v], rig->rest[3 * v + 1], rig->rest[3 * v + 2]);
      Eigen::Vector3d y = Eigen::Vector3d::Zero();
      for (std::size_t k = 0; k < 4; ++k)
        if (w.weights[v][k] > 0) y += w.weights[v][k] * (T[w.joints[v][k]] * x);
      for (int c = 0; c < 3; ++c) out_positions[3 * v + std::size_t(c)] = y[c];
    }
    return PAM_OK;
  });
}

}  // extern "C"

// --- Quad export (§5, Figure 10) -----------------------------------------------

namespace {

// The pole-quadrangulated, optionally Catmull-Clark-refined polygon mesh.
pam_status quad_mesh(pam::PolygonArrays& out, const char* fn, const pam_mesh* mesh, const pam_quad_options* options) {
  PAM_MESH_REQUIRED(fn);
  if (!options_ok(options, sizeof(pam_quad_options), fn, "options")) return PAM_ERR_INVALID_ARGUMENT;
  pam_quad_options o;
  pam_quad_options_init(&o);
  if (options) o = *options;
  PAM_REQUIRE(o.catmull_clark_levels <= 4, fn,
              "catmull_clark_levels must be between 0 and 4, got " + std::to_string(o.catmull_clark_levels));
  PAM_REQUIRE(!o.limit_positions || o.catmull_clark_levels >= 1, fn,
              "limit_positions needs catmull_clark_levels >= 1");
  if (const pam::Violation v = pam::validate(mesh->mesh))
    return fail(PAM_ERR_NOT_PAM, std::string(fn) + ": quad export needs a closed, valid PAM: " + v.message);
  out = pam::quadrangulate_poles(mesh->mesh);
  if (o.catmull_clark_levels >= 1) {
    pam::CatmullClarkResult r = pam::catmull_clark(out, int(o.catmull_clark_levels));
    out = std::move(r.mesh);
    if (o.limit_positions) out.positions = std::move(r.limit);
  }
  return PAM_OK;
}

}  // namespace

extern "C" {

void pam_quad_options_init(pam_quad_options* o) {
  if (!o) return;
  *o = pam_quad_options{sizeof(pam_quad_options), 1, 0};
}

pam_status pam_mesh_get_quad_mesh(double* out_positions, size_t vertex_capacity, uint32_t* out_sizes,
                                  size_t face_capacity, uint32_t* out_indices, size_t index_capacity,
                                  size_t* out_vertex_count, size_t* out_face_count, size_t* out_index_count,
                                  const pam_mesh* mesh, const pam_quad_options* options) {
  const char* fn = "pam_mesh_get_quad_mesh";
  return guarded(fn, [&]() -> pam_status {
    PAM_REQUIRE(out_vertex_count && out_face_count && out_index_count, fn, "a count out-pointer is NULL");
    pam::PolygonArrays q;
    if (const pam_status st = quad_mesh(q, fn, mesh, options); st != PAM_OK) return st;
    const std::size_t nv = q.positions.size() / 3;
    *out_vertex_count = nv;
    *out_face_count = q.sizes.size();
    *out_index_count = q.indices.size();
    if ((out_positions && vertex_capacity < nv) || (out_sizes && face_capacity < q.sizes.size()) ||
        (out_indices && index_capacity < q.indices.size()))
      return fail(PAM_ERR_BUFFER_TOO_SMALL, std::string(fn) + ": a buffer is too small (" + std::to_string(nv) +
                                                " vertices, " + std::to_string(q.sizes.size()) + " faces, " +
                                                std::to_string(q.indices.size()) + " indices needed)");
    if (out_positions) std::copy(q.positions.begin(), q.positions.end(), out_positions);
    if (out_sizes) std::copy(q.sizes.begin(), q.sizes.end(), out_sizes);
    if (out_indices) std::copy(q.indices.begin(), q.indices.end(), out_indices);
    return PAM_OK;
  });
}

pam_status pam_mesh_export_quads(const pam_mesh* mesh, const char* path, const pam_quad_options* options) {
  const char* fn = "pam_mesh_export_quads";
  return guarded(fn, [&]() -> pam_status {
    PAM_REQUIRE(path, fn, "path is NULL");
    pam::PolygonArrays q;
    if (const pam_status st = quad_mesh(q, fn, mesh, options); st != PAM_OK) return st;
    pam::save_polygons(q, path);
    return PAM_OK;
  });
}

}  // extern "C"
