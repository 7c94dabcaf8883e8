// libpam/capi — the auxiliary methods of §5: polar subdivision,
// simplification, refit and quad export (pam.h "Auxiliary methods", "Quad
// export").
#include "capi/boundary.h"

#include "convert/triangle_topology.h"
#include "io/mesh_files.h"
#include "process/quad_export.h"
#include "process/steps.h"

using namespace pam::capi;

namespace {

// The quad mesh the options ask for (checked), of a closed, valid PAM.
pam::PolygonArrays quads_of(const pam_mesh* mesh, const pam_quad_options* options) {
  const pam::Mesh& m = PAM_NEED_MESH().mesh;
  const pam_quad_options o = read_options(options);
  const pam::QuadOptions qo{o.catmull_clark_levels, o.limit_positions != 0};
  pam::check_quad_options(qo);  // first, so a bad option is named even on an invalid mesh
  require_valid_pam(m, "quad export");
  return pam::quad_mesh(m, qo);
}

}  // namespace

extern "C" {

pam_status pam_mesh_subdivide_polar(pam_mesh* mesh, uint32_t levels) {
  return guarded("pam_mesh_subdivide_polar", [&]() -> pam_status {
    pam_mesh& m = PAM_NEED_MESH();
    pam::check_polar_levels(levels);
    require_valid_pam(m.mesh, "polar subdivision");
    pam::polar_subdivide_step(m.mesh, &m.journal, levels);
    return PAM_OK;
  });
}

void pam_subdivide_options_init(pam_subdivide_options* o) {
  if (!o) return;
  *o = pam_subdivide_options{sizeof(pam_subdivide_options), pam::kDefaultPolarLevels, nullptr, nullptr};
}

pam_status pam_mesh_subdivide_polar_with_options(pam_mesh* mesh, const pam_subdivide_options* options) {
  return guarded("pam_mesh_subdivide_polar_with_options", [&]() -> pam_status {
    pam_mesh& m = PAM_NEED_MESH();
    const pam_subdivide_options o = read_options(options);
    pam::check_polar_levels(o.levels);
    require_valid_pam(m.mesh, "polar subdivision");
    pam::polar_subdivide_step(m.mesh, &m.journal, o.levels, fraction_callback(o.progress, o.progress_user));
    return PAM_OK;
  });
}

void pam_simplify_options_init(pam_simplify_options* o) {
  if (!o) return;
  const pam::SimplifyOptions d;  // the defaults, written once in libpam
  *o = pam_simplify_options{sizeof(pam_simplify_options), d.target_faces, d.max_removals,
                            d.regions ? 1 : 0, d.coregions ? 1 : 0};
}

pam_status pam_mesh_simplify(uint32_t* out_removed, pam_mesh* mesh,
                             const pam_simplify_options* options) {
  return guarded("pam_mesh_simplify", [&]() -> pam_status {
    pam_mesh& m = PAM_NEED_MESH();
    const pam_simplify_options o = read_options(options);
    require_valid_pam(m.mesh, "simplification");
    pam::SimplifyOptions so;
    so.target_faces = o.target_faces;
    so.max_removals = o.max_removals;
    so.regions = o.regions != 0;
    so.coregions = o.coregions != 0;
    const pam::SimplifyResult r = pam::simplify_step(m.mesh, &m.journal, so);
    if (out_removed) *out_removed = r.regions_removed + r.coregions_removed;
    return PAM_OK;
  });
}

void pam_refit_options_init(pam_refit_options* o) {
  if (!o) return;
  const pam::RefitOptions d;
  *o = pam_refit_options{sizeof(pam_refit_options), d.iterations, d.step, d.keep_poles ? 1 : 0,
                         d.fit_rounds, nullptr, nullptr};
}

pam_status pam_mesh_refit(pam_mesh* mesh, const double* positions, size_t vertex_count,
                          const uint32_t* triangles, size_t triangle_count,
                          const pam_refit_options* options) {
  return guarded("pam_mesh_refit", [&]() -> pam_status {
    pam_mesh& m = PAM_NEED_MESH();
    const pam_refit_options o = read_options(options);
    pam::RefitOptions ro;
    ro.iterations = o.iterations;
    ro.step = o.step;
    ro.keep_poles = o.keep_poles != 0;
    ro.fit_rounds = o.fit_rounds;
    ro.progress = fraction_callback(o.progress, o.progress_user);
    pam::check_refit_options(ro);  // options first: named before the meshes are looked at
    std::shared_ptr<const pam::TriangleMesh> source;
    pam::TriangleMesh given;
    if (vertex_count == 0 && triangle_count == 0) {
      // No source given (an empty one is never valid): the kept one, which
      // was checked when it was kept.
      PAM_REQUIRE(m.source, "no source mesh kept; pass one or call pam_mesh_set_source");
      source = m.source;
    } else {
      given = triangle_input(positions, vertex_count, triangles, triangle_count);
      pam::analyse_triangles(given);  // closed, manifold, finite: named errors before any change
    }
    require_valid_pam(m.mesh, "refitting");
    pam::refit_step(m.mesh, &m.journal, source ? *source : given, ro);
    return PAM_OK;
  });
}

void pam_quad_options_init(pam_quad_options* o) {
  if (!o) return;
  const pam::QuadOptions d;  // the defaults, written once in libpam
  *o = pam_quad_options{sizeof(pam_quad_options), d.catmull_clark_levels,
                        d.limit_positions ? 1 : 0};
}

pam_status pam_quad_mesh_create(pam_quad_mesh** out, const pam_mesh* mesh,
                                const pam_quad_options* options) {
  return guarded("pam_quad_mesh_create", [&]() -> pam_status {
    PAM_REQUIRE(out, "out is NULL");
    auto q = std::make_unique<pam_quad_mesh>(pam_quad_mesh{quads_of(mesh, options)});
    *out = q.release();
    return PAM_OK;
  });
}

void pam_quad_mesh_destroy(pam_quad_mesh* quads) { delete quads; }

#define PAM_NEED_QUADS() ::pam::capi::need(quads, "quads").arrays

pam_status pam_quad_mesh_get_counts(size_t* out_vertex_count, size_t* out_face_count,
                                    size_t* out_index_count, const pam_quad_mesh* quads) {
  return guarded("pam_quad_mesh_get_counts", [&]() -> pam_status {
    const pam::PolygonArrays& q = PAM_NEED_QUADS();
    if (out_vertex_count) *out_vertex_count = q.positions.size() / 3;
    if (out_face_count) *out_face_count = q.sizes.size();
    if (out_index_count) *out_index_count = q.indices.size();
    return PAM_OK;
  });
}

pam_status pam_quad_mesh_get_positions(double* out_positions, size_t capacity, size_t* out_count,
                                       const pam_quad_mesh* quads) {
  return guarded("pam_quad_mesh_get_positions", [&]() -> pam_status {
    const pam::PolygonArrays& q = PAM_NEED_QUADS();
    return fill_buffer(out_positions, capacity, out_count, q.positions.size() / 3,
                       [&](double* p) { std::copy(q.positions.begin(), q.positions.end(), p); });
  });
}

pam_status pam_quad_mesh_get_faces(uint32_t* out_sizes, size_t face_capacity,
                                   uint32_t* out_indices, size_t index_capacity,
                                   size_t* out_face_count, size_t* out_index_count,
                                   const pam_quad_mesh* quads) {
  return guarded("pam_quad_mesh_get_faces", [&]() -> pam_status {
    const pam::PolygonArrays& q = PAM_NEED_QUADS();
    set_count(out_face_count, q.sizes.size(), "out_face_count");
    set_count(out_index_count, q.indices.size(), "out_index_count");
    check_buffers({{out_sizes, face_capacity, q.sizes.size(), "sizes"},
                   {out_indices, index_capacity, q.indices.size(), "indices"}});
    if (out_sizes) std::copy(q.sizes.begin(), q.sizes.end(), out_sizes);
    if (out_indices) std::copy(q.indices.begin(), q.indices.end(), out_indices);
    return PAM_OK;
  });
}

pam_status pam_quad_mesh_save(const pam_quad_mesh* quads, const char* path) {
  return guarded("pam_quad_mesh_save", [&]() -> pam_status {
    const pam::PolygonArrays& q = PAM_NEED_QUADS();
    PAM_REQUIRE(path, "path is NULL");
    pam::save_polygons(q, path);
    return PAM_OK;
  });
}

}  // extern "C"
