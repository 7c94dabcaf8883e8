// libpam/capi — creating and reading meshes, validation and the kept source
// mesh (pam.h "Creating meshes", "Reading meshes", "Validation", "The kept
// source mesh").
#include "capi/boundary.h"

#include "convert/triangle_topology.h"
#include "io/mesh_files.h"
#include "mesh/fixtures.h"

using namespace pam::capi;

extern "C" {

// Every _options_init reads libpam's options structs: the defaults are
// written once, there.
void pam_label_options_init(pam_label_options* o) {
  if (!o) return;
  const pam::LabelOptions d;
  static_assert(int(pam::EdgeKind::Rib) == PAM_EDGE_RIB &&
                int(pam::EdgeKind::Spine) == PAM_EDGE_SPINE);
  *o = {sizeof(*o), d.seed_a, d.seed_b, pam_edge_kind(int(d.seed_kind))};
}
void pam_capsule_options_init(pam_capsule_options* o) {
  const pam::CapsuleOptions d;
  if (o) *o = {sizeof(*o), d.rib_loops, d.spines, d.radius, d.length};
}
void pam_torus_options_init(pam_torus_options* o) {
  const pam::TorusOptions d;
  if (o)
    *o = {sizeof(*o),    d.major_segments, d.minor_segments,
          d.major_radius, d.minor_radius,  d.ribs_around_tube ? 1 : 0};
}
void pam_junction_options_init(pam_junction_options* o) {
  const pam::JunctionOptions d;
  if (o) *o = {sizeof(*o), d.arc_vertices, d.loops_per_branch, d.branch_length, d.radius};
}
void pam_validate_options_init(pam_validate_options* o) {
  const pam::ValidateOptions d;
  if (o) *o = {sizeof(*o), d.check_positions ? 1 : 0, d.allow_rib_boundaries ? 1 : 0};
}

// --- creation ---------------------------------------------------------------

pam_status pam_mesh_create_from_polygons(pam_mesh** out, pam_violation* violation,
                                         const double* positions, size_t vertex_count,
                                         const uint32_t* face_sizes, size_t face_count,
                                         const uint32_t* face_indices, size_t index_count,
                                         const pam_label_options* options) {
  return guarded("pam_mesh_create_from_polygons", [&]() -> pam_status {
    PAM_REQUIRE(out, "out is NULL");
    PAM_REQUIRE(positions || vertex_count == 0, "positions is NULL");
    PAM_REQUIRE(face_sizes || face_count == 0, "face_sizes is NULL");
    PAM_REQUIRE(face_indices || index_count == 0, "face_indices is NULL");
    const pam::LabelOptions lo = to_label_options(options);
    return make_handle(out, with_violation(violation, [&] {
                         return pam::build_pam({positions, 3 * vertex_count},
                                               {face_sizes, face_count},
                                               {face_indices, index_count}, lo);
                       }));
  });
}

pam_status pam_mesh_create_from_file(pam_mesh** out, pam_violation* violation, const char* path,
                                     const pam_label_options* options) {
  return guarded("pam_mesh_create_from_file", [&]() -> pam_status {
    PAM_REQUIRE(out, "out is NULL");
    PAM_REQUIRE(path, "path is NULL");
    const pam::LabelOptions lo = to_label_options(options);
    return make_handle(out, with_violation(violation, [&] { return pam::load_mesh(path, lo); }));
  });
}

pam_status pam_mesh_clone(pam_mesh** out, const pam_mesh* mesh) {
  return guarded("pam_mesh_clone", [&]() -> pam_status {
    PAM_REQUIRE(out, "out is NULL");
    const pam_mesh& m = PAM_NEED_MESH();
    return make_handle(out, m.mesh, m.source);
  });
}

pam_status pam_mesh_create_empty(pam_mesh** out) {
  return guarded("pam_mesh_create_empty", [&]() -> pam_status {
    PAM_REQUIRE(out, "out is NULL");
    return make_handle(out, pam::Mesh());
  });
}

void pam_mesh_destroy(pam_mesh* mesh) { delete mesh; }

pam_status pam_mesh_create_capsule(pam_mesh** out, const pam_capsule_options* options) {
  return guarded("pam_mesh_create_capsule", [&]() -> pam_status {
    PAM_REQUIRE(out, "out is NULL");
    const pam_capsule_options o = read_options(options);
    return make_handle(out, pam::make_capsule(o.rib_loops, o.spines, o.radius, o.length));
  });
}

pam_status pam_mesh_create_torus(pam_mesh** out, const pam_torus_options* options) {
  return guarded("pam_mesh_create_torus", [&]() -> pam_status {
    PAM_REQUIRE(out, "out is NULL");
    const pam_torus_options o = read_options(options);
    return make_handle(out, pam::make_torus(o.major_segments, o.minor_segments, o.major_radius,
                                            o.minor_radius, o.ribs_around_tube != 0));
  });
}

pam_status pam_mesh_create_octahedron(pam_mesh** out, double size, int pole_axis) {
  return guarded("pam_mesh_create_octahedron", [&]() -> pam_status {
    PAM_REQUIRE(out, "out is NULL");
    return make_handle(out, pam::make_octahedron(size, pole_axis));
  });
}

pam_status pam_mesh_create_junction(pam_mesh** out, const pam_junction_options* options) {
  return guarded("pam_mesh_create_junction", [&]() -> pam_status {
    PAM_REQUIRE(out, "out is NULL");
    const pam_junction_options o = read_options(options);
    return make_handle(out, pam::make_junction(o.arc_vertices, o.loops_per_branch,
                                               o.branch_length, o.radius));
  });
}

pam_status pam_mesh_create_branch(pam_mesh** out, uint32_t rib_loops, uint32_t spines,
                                  double radius, double length) {
  return guarded("pam_mesh_create_branch", [&]() -> pam_status {
    PAM_REQUIRE(out, "out is NULL");
    return make_handle(out, pam::make_branch(rib_loops, spines, radius, length));
  });
}

// --- reading ----------------------------------------------------------------

pam_status pam_mesh_get_counts(pam_counts* out, const pam_mesh* mesh) {
  return guarded("pam_mesh_get_counts", [&]() -> pam_status {
    PAM_REQUIRE(out, "out is NULL");
    const pam::Mesh& m = PAM_NEED_MESH().mesh;
    check_output(out, "out");
    const pam::Structure& st = m.structure();
    pam_counts c{};
    c.vertices = m.n_vertices();
    c.edges = m.n_edges();
    c.faces = m.n_faces();
    for (pam::FH f : m.poly().faces()) (m.poly().valence(f) == 3 ? c.triangles : c.quads)++;
    for (pam::EH e : m.poly().edges()) (m.is_rib(e) ? c.rib_edges : c.spine_edges)++;
    c.poles = st.poles.size();
    c.regions = st.region_kind.size();
    for (auto k : st.region_kind)
      (k == pam::RegionKind::Polar ? c.polar_regions : c.annular_regions)++;
    c.coregions = st.coregion_count;
    c.rib_loops = st.rib_loop_count;
    c.skeleton_nodes = st.skeleton.node_count();
    c.skeleton_arcs = st.skeleton.arcs.size();
    write_output(out, c);
    return PAM_OK;
  });
}

pam_status pam_mesh_get_positions(double* out, size_t capacity, size_t* out_count,
                                  const pam_mesh* mesh) {
  return guarded("pam_mesh_get_positions", [&]() -> pam_status {
    const pam::Mesh& m = PAM_NEED_MESH().mesh;
    const std::size_t n = m.n_vertices();
    // capacity counts vertices (3 doubles each)
    return fill_buffer(out, capacity, out_count, n, [&](double* p) {
      const auto* pts = m.poly().points();
      for (std::size_t i = 0; i < n; ++i)
        for (int c = 0; c < 3; ++c) p[3 * i + std::size_t(c)] = pts[i][c];
    });
  });
}

pam_status pam_mesh_get_faces(uint32_t* out_sizes, size_t face_capacity, uint32_t* out_indices,
                              size_t index_capacity, size_t* out_face_count,
                              size_t* out_index_count, const pam_mesh* mesh) {
  return guarded("pam_mesh_get_faces", [&]() -> pam_status {
    const pam::PolyMesh& m = PAM_NEED_MESH().mesh.poly();
    std::size_t nidx = 0;
    for (pam::FH f : m.faces()) nidx += m.valence(f);
    set_count(out_face_count, m.n_faces(), "out_face_count");
    set_count(out_index_count, nidx, "out_index_count");
    check_buffers({{out_sizes, face_capacity, m.n_faces(), "sizes"},
                   {out_indices, index_capacity, nidx, "index"}});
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
  return guarded("pam_mesh_get_edges", [&]() -> pam_status {
    const pam::Mesh& pm = PAM_NEED_MESH().mesh;
    const pam::PolyMesh& m = pm.poly();
    const std::size_t n = m.n_edges();
    set_count(out_count, n);
    check_buffers({{out_vertices, capacity, n, "vertices"}, {out_kinds, capacity, n, "kinds"}});
    for (pam::EH e : m.edges()) {
      pam::HH h = m.halfedge_handle(e, 0);
      if (out_vertices) {
        out_vertices[2 * e.idx()] = std::uint32_t(m.from_vertex_handle(h).idx());
        out_vertices[2 * e.idx() + 1] = std::uint32_t(m.to_vertex_handle(h).idx());
      }
      if (out_kinds) out_kinds[e.idx()] = std::uint8_t(pm.kind(e));
    }
    return PAM_OK;
  });
}

pam_status pam_mesh_get_edge_kind(pam_edge_kind* out, const pam_mesh* mesh, uint32_t edge) {
  return guarded("pam_mesh_get_edge_kind", [&]() -> pam_status {
    PAM_REQUIRE(out, "out is NULL");
    const pam::Mesh& m = PAM_NEED_MESH().mesh;
    if (edge >= m.n_edges())
      raise(PAM_ERR_OUT_OF_RANGE, "edge " + std::to_string(edge) + " out of range (" +
                                      std::to_string(m.n_edges()) + " edges)");
    *out = m.is_rib(pam::EH(int(edge))) ? PAM_EDGE_RIB : PAM_EDGE_SPINE;
    return PAM_OK;
  });
}

pam_status pam_mesh_find_edge(uint32_t* out, const pam_mesh* mesh, uint32_t a, uint32_t b) {
  return guarded("pam_mesh_find_edge", [&]() -> pam_status {
    PAM_REQUIRE(out, "out is NULL");
    const pam::Mesh& m = PAM_NEED_MESH().mesh;
    *out = std::uint32_t(m.poly().edge_handle(halfedge(m, a, b)).idx());
    return PAM_OK;
  });
}

pam_status pam_mesh_get_poles(uint32_t* out, size_t capacity, size_t* out_count,
                              const pam_mesh* mesh) {
  return guarded("pam_mesh_get_poles", [&]() -> pam_status {
    return copy_array(out, capacity, out_count, PAM_NEED_MESH().mesh.structure().poles);
  });
}

pam_status pam_mesh_get_face_regions(uint32_t* out, size_t capacity, size_t* out_count,
                                     const pam_mesh* mesh) {
  return guarded("pam_mesh_get_face_regions", [&]() -> pam_status {
    return copy_array(out, capacity, out_count, PAM_NEED_MESH().mesh.structure().face_region);
  });
}

pam_status pam_mesh_get_region_kinds(uint8_t* out, size_t capacity, size_t* out_count,
                                     const pam_mesh* mesh) {
  return guarded("pam_mesh_get_region_kinds", [&]() -> pam_status {
    return copy_array(out, capacity, out_count, PAM_NEED_MESH().mesh.structure().region_kind);
  });
}

pam_status pam_mesh_get_face_coregions(uint32_t* out, size_t capacity, size_t* out_count,
                                       const pam_mesh* mesh) {
  return guarded("pam_mesh_get_face_coregions", [&]() -> pam_status {
    return copy_array(out, capacity, out_count, PAM_NEED_MESH().mesh.structure().face_coregion);
  });
}

pam_status pam_mesh_get_edge_rib_loops(int32_t* out, size_t capacity, size_t* out_count,
                                       const pam_mesh* mesh) {
  return guarded("pam_mesh_get_edge_rib_loops", [&]() -> pam_status {
    return copy_array(out, capacity, out_count, PAM_NEED_MESH().mesh.structure().edge_rib_loop);
  });
}

// --- validation ---------------------------------------------------------------

pam_status pam_mesh_validate(pam_violation* violation, const pam_mesh* mesh,
                             const pam_validate_options* options) {
  return guarded("pam_mesh_validate", [&]() -> pam_status {
    const pam::Mesh& m = PAM_NEED_MESH().mesh;
    check_violation_size(violation);
    const pam_validate_options o = read_options(options);
    pam::ValidateOptions vo;
    vo.check_positions = o.check_positions != 0;
    vo.allow_rib_boundaries = o.allow_rib_boundaries != 0;
    const pam::Violation v = pam::validate(m, vo);
    if (!v) return PAM_OK;
    fill_violation(violation, v);
    raise(PAM_ERR_NOT_PAM, std::string(pam::rule_name(v.rule)) + ": " + v.message);
  });
}

// --- the kept source mesh -------------------------------------------------------

pam_status pam_mesh_set_source(pam_mesh* mesh, const double* positions, size_t vertex_count,
                               const uint32_t* triangles, size_t triangle_count) {
  return guarded("pam_mesh_set_source", [&]() -> pam_status {
    pam_mesh& m = PAM_NEED_MESH();
    if (vertex_count == 0 && triangle_count == 0) {
      m.source.reset();
      return PAM_OK;
    }
    auto t = std::make_shared<pam::TriangleMesh>(
        triangle_input(positions, vertex_count, triangles, triangle_count));
    pam::analyse_triangles(*t);  // closed, manifold, finite, as pam_mesh_refit requires
    m.source = std::move(t);
    return PAM_OK;
  });
}

pam_status pam_mesh_get_source_counts(size_t* out_vertex_count, size_t* out_triangle_count,
                                      const pam_mesh* mesh) {
  return guarded("pam_mesh_get_source_counts", [&]() -> pam_status {
    const pam::TriangleMesh* t = PAM_NEED_MESH().source.get();
    if (out_vertex_count) *out_vertex_count = t ? std::size_t(t->positions.rows()) : 0;
    if (out_triangle_count) *out_triangle_count = t ? std::size_t(t->triangles.rows()) : 0;
    return PAM_OK;
  });
}

pam_status pam_mesh_get_source(double* out_positions, size_t vertex_capacity,
                               size_t* out_vertex_count, uint32_t* out_triangles,
                               size_t triangle_capacity, size_t* out_triangle_count,
                               const pam_mesh* mesh) {
  return guarded("pam_mesh_get_source", [&]() -> pam_status {
    const pam::TriangleMesh* t = PAM_NEED_MESH().source.get();
    static const pam::TriangleMesh none;  // no source: counts 0, 0
    fill_triangle_arrays(t ? *t : none, out_positions, vertex_capacity, out_vertex_count,
                         out_triangles, triangle_capacity, out_triangle_count);
    return PAM_OK;
  });
}

}  // extern "C"
