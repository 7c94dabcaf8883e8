// libpam/capi — the boundary helpers declared in boundary.h.
#include "capi/boundary.h"

#include <array>
#include <cstdio>

namespace pam::capi {

thread_local std::string t_error;

void fill_triangle_arrays(const pam::TriangleMesh& t, double* out_positions,
                          std::size_t vertex_capacity, std::size_t* out_vertex_count,
                          std::uint32_t* out_triangles, std::size_t triangle_capacity,
                          std::size_t* out_triangle_count) {
  const std::size_t nv = std::size_t(t.positions.rows()), nt = std::size_t(t.triangles.rows());
  set_count(out_vertex_count, nv, "out_vertex_count");
  set_count(out_triangle_count, nt, "out_triangle_count");
  check_buffers({{out_positions, vertex_capacity, nv, "positions"},
                 {out_triangles, triangle_capacity, nt, "triangles"}});
  if (out_positions)
    for (std::size_t v = 0; v < nv; ++v)
      for (int c = 0; c < 3; ++c)
        out_positions[3 * v + std::size_t(c)] = t.positions(Eigen::Index(v), c);
  if (out_triangles)
    for (std::size_t i = 0; i < nt; ++i)
      for (int c = 0; c < 3; ++c)
        out_triangles[3 * i + std::size_t(c)] = std::uint32_t(t.triangles(Eigen::Index(i), c));
}

void check_vertices(const pam::Mesh& mesh, std::initializer_list<std::uint32_t> ids) {
  const std::size_t nv = mesh.n_vertices();
  for (std::uint32_t v : ids)
    if (v >= nv)
      raise(PAM_ERR_OUT_OF_RANGE, "vertex " + std::to_string(v) + " out of range (" +
                                      std::to_string(nv) + " vertices)");
}

void check_face(const pam::Mesh& mesh, std::uint32_t face) {
  if (face >= mesh.n_faces())
    raise(PAM_ERR_OUT_OF_RANGE, "face " + std::to_string(face) + " out of range (" +
                                    std::to_string(mesh.n_faces()) + " faces)");
}

void check_loop(const pam::Mesh& mesh, std::uint32_t loop) {
  const std::size_t n = mesh.structure().rib_loop_count;
  if (loop >= n)
    raise(PAM_ERR_OUT_OF_RANGE,
          "rib loop " + std::to_string(loop) + " out of range (" + std::to_string(n) + " loops)");
}

pam::Camera camera_of(const pam_camera* c) {
  PAM_REQUIRE(c, "camera is NULL");
  const pam_camera o = read_options(c, "camera");
  std::array<double, 16> v, p;
  std::copy(o.view, o.view + 16, v.begin());
  std::copy(o.projection, o.projection + 16, p.begin());
  return pam::make_camera(v, p, o.width, o.height);
}

pam::HH halfedge(const pam::Mesh& mesh, std::uint32_t a, std::uint32_t b) {
  check_vertices(mesh, {a, b});
  const pam::HH h = mesh.poly().find_halfedge(pam::VH(int(a)), pam::VH(int(b)));
  if (!h.is_valid())
    raise(PAM_ERR_OUT_OF_RANGE,
          "vertices " + std::to_string(a) + " and " + std::to_string(b) + " are not adjacent");
  return h;
}

pam::HH boundary_halfedge(const pam::Mesh& mesh, std::uint32_t a, std::uint32_t b,
                          const std::string& what) {
  check_vertices(mesh, {a, b});
  const pam::HH h = mesh.poly().find_halfedge(pam::VH(int(a)), pam::VH(int(b)));
  PAM_REQUIRE(h.is_valid() && mesh.poly().is_boundary(h),
              what + " is not a boundary edge in the loop's direction");
  return h;
}

void check_finite(const double* values, std::size_t n, const char* name) {
  for (std::size_t i = 0; i < n; ++i)
    if (!std::isfinite(values[i]))
      raise(PAM_ERR_NON_FINITE, std::string(name) + "[" + std::to_string(i) + "] is not finite");
}

void require_valid_pam(const pam::Mesh& mesh, const char* what) {
  if (const pam::Violation v = pam::validate(mesh))
    raise(PAM_ERR_NOT_PAM, std::string(what) + " needs a closed, valid PAM: " + v.message);
}

pam_status make_handle(pam_mesh** out, pam::Mesh mesh,
                       std::shared_ptr<const pam::TriangleMesh> source) {
  *out = new pam_mesh{std::move(mesh), {}, std::move(source), {}, 0, 0};
  return PAM_OK;
}

pam::LabelOptions to_label_options(const pam_label_options* options) {
  const pam_label_options o = read_options(options);
  pam::LabelOptions l;
  l.seed_a = o.seed_vertex_a;
  l.seed_b = o.seed_vertex_b;
  const int kind = enum_value(o.seed_kind);
  if (kind != PAM_EDGE_RIB && kind != PAM_EDGE_SPINE)
    raise(PAM_ERR_INVALID_ARGUMENT,
          "seed_kind must be PAM_EDGE_RIB or PAM_EDGE_SPINE, got " + std::to_string(kind));
  l.seed_kind = kind == PAM_EDGE_RIB ? pam::EdgeKind::Rib : pam::EdgeKind::Spine;
  return l;
}

void fill_violation(pam_violation* out, const pam::Violation& v) {
  if (!out) return;
  pam_violation r{};
  r.rule = pam_rule(int(v.rule));
  r.element = pam_element(int(v.element));
  r.ids[0] = v.ids[0];
  r.ids[1] = v.ids[1];
  std::snprintf(r.message, sizeof(r.message), "%s", v.message.c_str());
  write_output(out, r);
}

void check_violation_size(const pam_violation* out) { check_output(out, "violation"); }

Eigen::MatrixX3d position_input(const double* positions, std::size_t vertex_count) {
  PAM_REQUIRE(positions || vertex_count == 0, "positions is NULL");
  Eigen::MatrixX3d out(Eigen::Index(vertex_count), 3);
  for (std::size_t v = 0; v < vertex_count; ++v)
    for (int c = 0; c < 3; ++c) {
      const double x = positions[3 * v + std::size_t(c)];
      if (!std::isfinite(x))
        raise(PAM_ERR_NON_FINITE, "positions[" + std::to_string(3 * v + std::size_t(c)) +
                                      "] (vertex " + std::to_string(v) + ") is not finite");
      out(Eigen::Index(v), c) = x;
    }
  return out;
}

pam::TriangleMesh triangle_input(const double* positions, std::size_t vertex_count,
                                 const std::uint32_t* triangles, std::size_t triangle_count) {
  PAM_REQUIRE(positions || vertex_count == 0, "positions is NULL");
  PAM_REQUIRE(triangles || triangle_count == 0, "triangles is NULL");
  PAM_REQUIRE(vertex_count < (std::size_t(1) << 31) && triangle_count < (std::size_t(1) << 31),
              "mesh too large");
  pam::TriangleMesh t;
  t.positions = position_input(positions, vertex_count);
  t.triangles.resize(Eigen::Index(triangle_count), 3);
  for (std::size_t i = 0; i < triangle_count; ++i)
    for (int c = 0; c < 3; ++c) {
      const std::uint32_t v = triangles[3 * i + std::size_t(c)];
      PAM_REQUIRE(v < vertex_count, "triangle " + std::to_string(i) + " uses vertex " +
                                        std::to_string(v) + " of " + std::to_string(vertex_count));
      t.triangles(Eigen::Index(i), c) = int(v);
    }
  return t;
}

}  // namespace pam::capi
