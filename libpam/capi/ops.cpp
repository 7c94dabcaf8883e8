// libpam/capi — editing and the primitive operations of §3.1 (pam.h
// "Editing", "Primitive operations"). Each op journals itself in libpam.
#include "capi/boundary.h"

#include "mesh/skeleton_queries.h"
#include "ops/attach_feature.h"
#include "ops/cap.h"
#include "ops/contract_coregion.h"
#include "ops/contract_region.h"
#include "ops/incise.h"
#include "ops/move_vertices.h"
#include "ops/refine_coregion.h"
#include "ops/refine_region.h"
#include "ops/remove_feature.h"
#include "ops/split_component.h"
#include "ops/stitch.h"

#include <array>
#include <optional>
#include <span>

using namespace pam::capi;

namespace {

template <class Op>
pam_status refine_call(const char* fn, uint32_t* out_first, size_t* out_count, pam_mesh* mesh,
                       uint32_t face, double t, Op&& op) {
  return guarded(fn, [&]() -> pam_status {
    pam_mesh& m = PAM_NEED_MESH();
    check_face(m.mesh, face);
    PAM_REQUIRE(std::isfinite(t) && t > 0 && t < 1,
                "t must lie strictly between 0 and 1, got " + std::to_string(t));
    const std::size_t first = m.mesh.n_vertices();
    const std::size_t n = op(m.mesh, &m.journal, pam::FH(int(face)), t);
    if (out_first) *out_first = std::uint32_t(first);
    if (out_count) *out_count = n;
    return PAM_OK;
  });
}

template <class Op>
pam_status contract_call(const char* fn, pam_mesh* mesh, uint32_t face, Op&& op) {
  return guarded(fn, [&]() -> pam_status {
    pam_mesh& m = PAM_NEED_MESH();
    check_face(m.mesh, face);
    op(m.mesh, &m.journal, pam::FH(int(face)));
    return PAM_OK;
  });
}

}  // namespace

extern "C" {

pam_status pam_mesh_set_positions(pam_mesh* mesh, const uint32_t* ids, size_t count,
                                  const double* positions) {
  return guarded("pam_mesh_set_positions", [&]() -> pam_status {
    pam_mesh& m = PAM_NEED_MESH();
    PAM_REQUIRE(positions || count == 0, "positions is NULL");
    const std::size_t nv = m.mesh.n_vertices();
    PAM_REQUIRE(ids || count == nv, "ids is NULL, so count must be the vertex count " +
                                        std::to_string(nv) + ", got " + std::to_string(count));
    if (count == 0) return PAM_OK;  // (an empty id list would mean "all" to the op)
    pam::set_positions(m.mesh, &m.journal,
                       ids ? std::span<const std::uint32_t>(ids, count)
                           : std::span<const std::uint32_t>(),
                       {positions, 3 * count});
    return PAM_OK;
  });
}

pam_status pam_mesh_transform(pam_mesh* mesh, const double matrix[16]) {
  return guarded("pam_mesh_transform", [&]() -> pam_status {
    pam_mesh& m = PAM_NEED_MESH();
    PAM_REQUIRE(matrix, "matrix is NULL");
    std::array<double, 16> a;
    std::copy(matrix, matrix + 16, a.begin());
    pam::transform(m.mesh, &m.journal, a);
    return PAM_OK;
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

pam_status pam_mesh_contract_region(pam_mesh* mesh, uint32_t face) {
  return contract_call(
      "pam_mesh_contract_region", mesh, face,
      [](pam::Mesh& m, pam::Journal* j, pam::FH f) { pam::contract_region(m, j, f); });
}

pam_status pam_mesh_contract_coregion(pam_mesh* mesh, uint32_t face) {
  return contract_call(
      "pam_mesh_contract_coregion", mesh, face,
      [](pam::Mesh& m, pam::Journal* j, pam::FH f) { pam::contract_coregion(m, j, f); });
}

pam_status pam_mesh_incise(uint32_t* out_first, pam_mesh* mesh, const uint32_t* path,
                           size_t path_count) {
  return guarded("pam_mesh_incise", [&]() -> pam_status {
    pam_mesh& m = PAM_NEED_MESH();
    PAM_REQUIRE(path, "path is NULL");
    PAM_REQUIRE(path_count >= 2, "the path needs at least 2 vertices");
    const std::size_t nv = m.mesh.n_vertices();
    std::vector<pam::VH> vs;
    for (std::size_t i = 0; i < path_count; ++i) {
      if (path[i] >= nv)
        raise(PAM_ERR_OUT_OF_RANGE, "path[" + std::to_string(i) + "] = " + std::to_string(path[i]) +
                                        " out of range (" + std::to_string(nv) + " vertices)");
      vs.emplace_back(int(path[i]));
    }
    pam::incise(m.mesh, &m.journal, vs);
    if (out_first) *out_first = std::uint32_t(nv);
    return PAM_OK;
  });
}

pam_status pam_mesh_get_boundary_loops(uint32_t* out_sizes, size_t loop_capacity,
                                       uint32_t* out_vertices, size_t vertex_capacity,
                                       size_t* out_loop_count, size_t* out_vertex_count,
                                       const pam_mesh* mesh) {
  return guarded("pam_mesh_get_boundary_loops", [&]() -> pam_status {
    const pam::Mesh& m = PAM_NEED_MESH().mesh;
    PAM_REQUIRE(out_loop_count, "out_loop_count is NULL");
    PAM_REQUIRE(out_vertex_count, "out_vertex_count is NULL");
    const auto loops = pam::boundary_loops(m);
    std::size_t total = 0;
    for (const auto& l : loops) total += l.size();
    *out_loop_count = loops.size();
    *out_vertex_count = total;
    check_buffers({{out_sizes, loop_capacity, loops.size(), "sizes"},
                   {out_vertices, vertex_capacity, total, "vertex"}});
    std::size_t at = 0;
    for (std::size_t i = 0; i < loops.size(); ++i) {
      if (out_sizes) out_sizes[i] = std::uint32_t(loops[i].size());
      for (pam::HH h : loops[i]) {
        if (out_vertices) out_vertices[at] = std::uint32_t(m.poly().from_vertex_handle(h).idx());
        ++at;
      }
    }
    return PAM_OK;
  });
}

pam_status pam_mesh_cap_boundary(uint32_t* out_pole, pam_mesh* mesh, uint32_t a, uint32_t b,
                                 const double* position) {
  return guarded("pam_mesh_cap_boundary", [&]() -> pam_status {
    pam_mesh& m = PAM_NEED_MESH();
    const pam::HH h = boundary_halfedge(
        m.mesh, a, b, "vertices " + std::to_string(a) + " -> " + std::to_string(b));
    std::optional<OpenMesh::Vec3d> p;
    if (position) {
      check_finite(position, 3, "position");
      p = OpenMesh::Vec3d(position[0], position[1], position[2]);
    }
    const pam::VH pole = pam::cap_boundary(m.mesh, &m.journal, h, p);
    if (out_pole) *out_pole = std::uint32_t(pole.idx());
    return PAM_OK;
  });
}

pam_status pam_mesh_attach_feature(pam_mesh* mesh, uint32_t a, uint32_t b, const pam_mesh* feature,
                                   int32_t rotation) {
  return guarded("pam_mesh_attach_feature", [&]() -> pam_status {
    pam_mesh& m = PAM_NEED_MESH();
    PAM_REQUIRE(feature, "feature is NULL");
    PAM_REQUIRE(feature != mesh, "a mesh cannot be attached to itself");
    const pam::HH h = boundary_halfedge(
        m.mesh, a, b, "vertices " + std::to_string(a) + " -> " + std::to_string(b));
    pam::attach_feature(m.mesh, &m.journal, h, feature->mesh, rotation);
    return PAM_OK;
  });
}

pam_status pam_mesh_stitch_boundaries(pam_mesh* mesh, uint32_t a1, uint32_t b1, uint32_t a2,
                                      uint32_t b2, int32_t rotation) {
  return guarded("pam_mesh_stitch_boundaries", [&]() -> pam_status {
    pam_mesh& m = PAM_NEED_MESH();
    check_vertices(m.mesh, {a1, b1, a2, b2});
    const pam::HH h1 = boundary_halfedge(m.mesh, a1, b1, "a1 -> b1");
    const pam::HH h2 = boundary_halfedge(m.mesh, a2, b2, "a2 -> b2");
    pam::stitch_boundaries(m.mesh, &m.journal, h1, h2, rotation);
    return PAM_OK;
  });
}

pam_status pam_mesh_split_component(pam_mesh** out_piece, pam_mesh* mesh, uint32_t face) {
  return guarded("pam_mesh_split_component", [&]() -> pam_status {
    PAM_REQUIRE(out_piece, "out_piece is NULL");
    pam_mesh& m = PAM_NEED_MESH();
    check_face(m.mesh, face);
    // Allocate the handle first so nothing can fail after the mesh changed.
    auto holder = std::make_unique<pam_mesh>();
    pam::SplitResult r = pam::split_component(m.mesh, &m.journal, pam::FH(int(face)));
    holder->mesh = std::move(r.piece);
    *out_piece = holder.release();
    return PAM_OK;
  });
}

pam_status pam_mesh_remove_feature(uint32_t* out_pole, pam_mesh* mesh, uint32_t a, uint32_t b) {
  return guarded("pam_mesh_remove_feature", [&]() -> pam_status {
    pam_mesh& m = PAM_NEED_MESH();
    check_vertices(m.mesh, {a, b});
    const pam::HH h = m.mesh.poly().find_halfedge(pam::VH(int(a)), pam::VH(int(b)));
    PAM_REQUIRE(h.is_valid(), "vertices " + std::to_string(a) + " and " + std::to_string(b) +
                                  " are not adjacent");
    const pam::RemoveFeatureResult r = pam::remove_feature(m.mesh, &m.journal, h);
    if (out_pole) *out_pole = r.pole.is_valid() ? std::uint32_t(r.pole.idx()) : UINT32_MAX;
    return PAM_OK;
  });
}

}  // extern "C"
