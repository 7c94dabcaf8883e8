// libpam/capi — scalar fields and triangle mesh -> PAM conversion (§4), and
// the built-in example input (pam.h "Scalar fields for conversion",
// "Triangle mesh -> PAM conversion").
#include "capi/boundary.h"

#include "convert/conversion.h"
#include "examples/implicit_creature.h"


using namespace pam::capi;

namespace {

// Field values into a caller's buffer (query-then-fill of vertex_count values).
bool field_buffer(double* out, size_t capacity, size_t* out_count, size_t vertex_count) {
  set_count(out_count, vertex_count);
  return check_buffers({{out, capacity, vertex_count, "values"}});
}

void copy_field(const Eigen::VectorXd& f, double* out) {
  for (Eigen::Index v = 0; v < f.size(); ++v)
    if (!std::isfinite(f[v]))
      raise(PAM_ERR_NON_FINITE, "field value " + std::to_string(v) + " is not finite");
  std::copy(f.data(), f.data() + f.size(), out);
}

// The C options as libpam's field choice. The arrays are the caller's: the
// choice only lives as long as the call.
pam::FieldChoice field_choice(const pam_convert_options& o, std::size_t vertex_count) {
  pam::FieldChoice c;
  switch (enum_value(o.field)) {
    case PAM_FIELD_AUTOMATIC:
      c.kind = pam::FieldKind::Automatic;
      // persistence is the single-extremity finder's parameter: a value
      // other than its default asks for that finder; the default finder
      // (average geodesic distance) has its own scale.
      if (o.persistence > 0 && o.persistence != pam::AutoConstraintOptions{}.persistence) {
        c.automatic.finder = pam::TipFinder::SingleExtremity;
        c.automatic.persistence = o.persistence;
      }
      return c;
    case PAM_FIELD_HARMONIC:
      c.kind = pam::FieldKind::Harmonic;
      PAM_REQUIRE(o.constraint_count == 0 || (o.constraint_vertices && o.constraint_values),
                  "constraint arrays are NULL");
      check_finite(o.constraint_values, o.constraint_count, "constraint_values");
      for (std::size_t i = 0; i < o.constraint_count; ++i)
        c.constraints.vertices.emplace_back(o.constraint_vertices[i], o.constraint_values[i]);
      return c;
    case PAM_FIELD_COORDINATE:
      c.kind = pam::FieldKind::Coordinate;
      c.axis = Eigen::Vector3d(o.axis[0], o.axis[1], o.axis[2]);
      return c;
    case PAM_FIELD_GIVEN:
      c.kind = pam::FieldKind::Given;
      PAM_REQUIRE(o.field_values, "field_values is NULL for PAM_FIELD_GIVEN");
      PAM_REQUIRE(o.field_value_count == 0 || o.field_value_count == vertex_count,
                  "field_value_count is " + std::to_string(o.field_value_count) + " for " +
                      std::to_string(vertex_count) + " vertices");
      // field_value_count 0 trusts the caller to pass one value per vertex.
      c.values = {o.field_values, vertex_count};
      return c;
  }
  raise(PAM_ERR_INVALID_ARGUMENT,
        "options->field is " + std::to_string(enum_value(o.field)) + ", not a pam_field_kind");
}

pam::ConvertOptions convert_options(const pam_convert_options& o) {
  pam::ConvertOptions co;
  co.slices = o.slices;
  co.target_edge = o.target_edge;
  co.zero_level_samples = o.zero_level_samples;
  co.adaptive_sampling = o.adaptive_sampling != 0;
  co.spacing = o.surface_spacing ? pam::LevelSpacing::Surface : pam::LevelSpacing::Field;
  co.fit_tolerance = o.fit_tolerance;
  co.fit_rounds = o.fit_rounds;
  co.report_distance = o.report_distance != 0;
  co.strict_orientation = o.strict_orientation != 0;
  if (o.progress)
    co.progress = [progress = o.progress, user = o.progress_user](pam::ConvertStage stage,
                                                                  double fraction) {
      return progress(pam_convert_stage(int(stage)), fraction, user) == 0;
    };
  return co;
}

// Converts `input` and keeps the mesh as converted (unused vertices
// dropped, inward parts flipped) with the result (pam_mesh_set_source).
pam_status run_conversion(pam_mesh** out, pam_convert_report* report, const pam::TriangleMesh& input,
                          const pam_convert_options& o, std::uint32_t split_faces = 0) {
  check_output(report, "report");
  const std::size_t nv = std::size_t(input.positions.rows());
  pam::Conversion c = pam::run_conversion(input, field_choice(o, nv), convert_options(o));
  if (report) {
    const pam::ConvertReport& x = c.result.report;
    write_output(report, pam_convert_report{0,
                                            x.triangles_in,
                                            x.components,
                                            x.genus,
                                            x.levels,
                                            x.inserted_levels,
                                            x.faces,
                                            x.quads,
                                            x.triangles,
                                            x.poles,
                                            x.regions,
                                            x.skeleton_nodes,
                                            x.diagonal,
                                            x.max_distance,
                                            x.rms_distance,
                                            c.field_seconds,
                                            x.seconds,
                                            x.folded_edges,
                                            x.input_folded_edges,
                                            x.worst_scaled_jacobian,
                                            x.flipped_parts,
                                            x.dropped_vertices,
                                            split_faces});
  }
  auto source = std::make_shared<const pam::TriangleMesh>(std::move(c.input));
  return make_handle(out, std::move(c.result.pam), std::move(source));
}

}  // namespace

extern "C" {

pam_status pam_field_compute_harmonic(double* out, size_t capacity, size_t* out_count,
                              const double* positions, size_t vertex_count,
                              const uint32_t* triangles, size_t triangle_count,
                              const uint32_t* constraint_vertices, const double* constraint_values,
                              size_t constraint_count) {
  return guarded("pam_field_compute_harmonic", [&]() -> pam_status {
    PAM_REQUIRE(out_count, "out_count is NULL");
    PAM_REQUIRE(positions || vertex_count == 0, "positions is NULL");
    PAM_REQUIRE(triangles || triangle_count == 0, "triangles is NULL");
    PAM_REQUIRE((constraint_vertices && constraint_values) || constraint_count == 0,
                "constraint arrays are NULL");
    if (!field_buffer(out, capacity, out_count, vertex_count)) return PAM_OK;
    const pam::TriangleMesh t = triangle_input(positions, vertex_count, triangles, triangle_count);
    check_finite(constraint_values, constraint_count, "constraint_values");
    pam::FieldConstraints c;
    for (size_t i = 0; i < constraint_count; ++i)
      c.vertices.emplace_back(constraint_vertices[i], constraint_values[i]);
    const Eigen::VectorXd f = pam::harmonic_field(t, c);
    std::copy(f.data(), f.data() + f.size(), out);
    return PAM_OK;
  });
}

pam_status pam_field_compute_coordinate(double* out, size_t capacity, size_t* out_count,
                                const double* positions, size_t vertex_count,
                                const double axis[3]) {
  return guarded("pam_field_compute_coordinate", [&]() -> pam_status {
    PAM_REQUIRE(out_count, "out_count is NULL");
    PAM_REQUIRE(positions || vertex_count == 0, "positions is NULL");
    PAM_REQUIRE(axis, "axis is NULL");
    if (!field_buffer(out, capacity, out_count, vertex_count)) return PAM_OK;
    check_finite(axis, 3, "axis");
    pam::TriangleMesh t;
    t.positions = position_input(positions, vertex_count);
    const Eigen::VectorXd f = pam::coordinate_field(t, Eigen::Vector3d(axis[0], axis[1], axis[2]));
    std::copy(f.data(), f.data() + f.size(), out);
    return PAM_OK;
  });
}

void pam_convert_options_init(pam_convert_options* o) {
  if (!o) return;
  // The defaults, written once in libpam's ConvertOptions and FieldChoice.
  *o = pam_convert_options{};
  o->struct_size = sizeof(*o);
  const pam::ConvertOptions d;
  const pam::FieldChoice f;
  o->slices = d.slices;
  o->target_edge = d.target_edge;
  o->zero_level_samples = d.zero_level_samples;
  o->adaptive_sampling = d.adaptive_sampling ? 1 : 0;
  o->surface_spacing = d.spacing == pam::LevelSpacing::Surface ? 1 : 0;
  o->fit_tolerance = d.fit_tolerance;
  o->fit_rounds = d.fit_rounds;
  o->report_distance = d.report_distance ? 1 : 0;
  static_assert(int(pam::FieldKind::Automatic) == PAM_FIELD_AUTOMATIC &&
                int(pam::FieldKind::Given) == PAM_FIELD_GIVEN);
  o->field = pam_field_kind(int(f.kind));
  for (int c = 0; c < 3; ++c) o->axis[c] = f.axis[c];
  o->persistence = f.automatic.persistence;
}

pam_status pam_convert_run(pam_mesh** out, pam_convert_report* report, const double* positions,
                           size_t vertex_count, const uint32_t* triangles, size_t triangle_count,
                           const pam_convert_options* options) {
  return guarded("pam_convert_run", [&]() -> pam_status {
    PAM_REQUIRE(out, "out is NULL");
    return run_conversion(out, report,
                          triangle_input(positions, vertex_count, triangles, triangle_count),
                          read_options(options));
  });
}

pam_status pam_convert_run_file(pam_mesh** out, pam_convert_report* report, const char* path,
                            const pam_convert_options* options) {
  return guarded("pam_convert_run_file", [&]() -> pam_status {
    PAM_REQUIRE(out, "out is NULL");
    PAM_REQUIRE(path, "path is NULL");
    const pam_convert_options o = read_options(options);
    PAM_REQUIRE(enum_value(o.field) != PAM_FIELD_GIVEN || o.field_value_count != 0,
                "a given field needs field_value_count: the file's vertex count is not known in "
                "advance");
    std::uint32_t split = 0;
    const pam::TriangleMesh t = pam::triangles_from_polygons(pam::read_polygons(path), &split);
    return run_conversion(out, report, t, o, split);
  });
}

pam_status pam_convert_run_polygons(pam_mesh** out, pam_convert_report* report,
                                    const double* positions, size_t vertex_count,
                                    const uint32_t* face_sizes, size_t face_count,
                                    const uint32_t* face_indices,
                                    const pam_convert_options* options) {
  return guarded("pam_convert_run_polygons", [&]() -> pam_status {
    PAM_REQUIRE(out, "out is NULL");
    PAM_REQUIRE(positions || vertex_count == 0, "positions is NULL");
    PAM_REQUIRE(face_sizes || face_count == 0, "face_sizes is NULL");
    PAM_REQUIRE(vertex_count < (std::size_t(1) << 31) && face_count < (std::size_t(1) << 31),
                "mesh too large");
    check_finite(positions, 3 * vertex_count, "positions");
    pam::PolygonArrays a;
    a.positions.assign(positions, positions + 3 * vertex_count);
    a.sizes.assign(face_sizes, face_sizes + face_count);
    std::size_t corners = 0;
    for (std::uint32_t k : a.sizes) corners += k;
    PAM_REQUIRE(face_indices || corners == 0, "face_indices is NULL");
    a.indices.assign(face_indices, face_indices + corners);
    const pam_convert_options o = read_options(options);
    std::uint32_t split = 0;
    const pam::TriangleMesh t = pam::triangles_from_polygons(a, &split);
    return run_conversion(out, report, t, o, split);
  });
}

pam_status pam_field_compute(double* out, size_t capacity, size_t* out_count,
                             const double* positions, size_t vertex_count,
                             const uint32_t* triangles, size_t triangle_count,
                             const pam_convert_options* options) {
  return guarded("pam_field_compute", [&]() -> pam_status {
    PAM_REQUIRE(out_count, "out_count is NULL");
    const pam_convert_options o = read_options(options);
    const pam::TriangleMesh t = triangle_input(positions, vertex_count, triangles, triangle_count);
    if (!out) {  // a query: the input is checked, the field not solved
      pam::analyse_triangles(t);
      *out_count = vertex_count;
      return PAM_OK;
    }
    field_buffer(out, capacity, out_count, vertex_count);
    copy_field(pam::conversion_field(t, pam::analyse_triangles(t), field_choice(o, vertex_count)),
               out);
    return PAM_OK;
  });
}

pam_status pam_field_find_constraints(uint32_t* out_vertices, double* out_values,
                                        size_t capacity, size_t* out_count,
                                        const double* positions, size_t vertex_count,
                                        const uint32_t* triangles, size_t triangle_count,
                                        double persistence) {
  return guarded("pam_field_find_constraints", [&]() -> pam_status {
    PAM_REQUIRE(out_count, "out_count is NULL");
    PAM_REQUIRE(std::isfinite(persistence), "persistence is not finite");
    const pam::TriangleMesh t = triangle_input(positions, vertex_count, triangles, triangle_count);
    pam::AutoConstraintOptions ao;
    // The single-extremity finder's parameter, as in field_choice.
    if (persistence > 0 && persistence != pam::AutoConstraintOptions{}.persistence) {
      ao.finder = pam::TipFinder::SingleExtremity;
      ao.persistence = persistence;
    }
    const pam::FieldConstraints c =
        pam::automatic_constraints(pam::find_protrusions(t, pam::analyse_triangles(t), ao));
    set_count(out_count, c.vertices.size());
    check_buffers({{out_vertices, capacity, c.vertices.size(), "vertices"},
                   {out_values, capacity, c.vertices.size(), "values"}});
    for (size_t i = 0; i < c.vertices.size(); ++i) {
      if (out_vertices) out_vertices[i] = c.vertices[i].first;
      if (out_values) out_values[i] = c.vertices[i].second;
    }
    return PAM_OK;
  });
}

pam_status pam_example_create_creature(double* out_positions, size_t position_capacity,
                                size_t* out_vertex_count, uint32_t* out_triangles,
                                size_t triangle_capacity, size_t* out_triangle_count,
                                double* out_tips, uint32_t legs, uint32_t resolution) {
  return guarded("pam_example_create_creature", [&]() -> pam_status {
    PAM_REQUIRE(out_vertex_count && out_triangle_count,
                "out_vertex_count or out_triangle_count is NULL");
    PAM_REQUIRE(legs <= 8, "legs must be at most 8");
    PAM_REQUIRE(resolution >= 24 && resolution <= 2000, "resolution must be between 24 and 2000");
    pam::CreatureOptions co;
    co.legs = legs;
    co.resolution = resolution;
    fill_triangle_arrays(pam::make_creature(co), out_positions, position_capacity,
                         out_vertex_count, out_triangles, triangle_capacity, out_triangle_count);
    if (out_tips) {
      const std::vector<Eigen::Vector3d> tips = pam::creature_tips(co);
      for (size_t i = 0; i < tips.size(); ++i)
        for (int c = 0; c < 3; ++c) out_tips[3 * i + std::size_t(c)] = tips[i][c];
    }
    return PAM_OK;
  });
}

}  // extern "C"
