// libpam/capi — the line skeleton of §3 (pam.h "The line skeleton").
#include "capi/boundary.h"

#include "mesh/skeleton_queries.h"

using namespace pam::capi;

extern "C" {

pam_status pam_skeleton_get_nodes(double* out_positions, uint8_t* out_kinds, size_t capacity,
                                  size_t* out_count, const pam_mesh* mesh) {
  return guarded("pam_skeleton_get_nodes", [&]() -> pam_status {
    const pam::Mesh& m = PAM_NEED_MESH().mesh;
    const pam::Skeleton& s = m.structure().skeleton;
    const std::size_t n = s.node_count();
    set_count(out_count, n);
    check_buffers({{out_positions, capacity, n, "positions"}, {out_kinds, capacity, n, "kinds"}});
    if (out_positions) {
      const auto pos = m.node_positions();
      for (std::size_t i = 0; i < n; ++i)
        for (int c = 0; c < 3; ++c) out_positions[3 * i + std::size_t(c)] = pos[i][c];
    }
    if (out_kinds)
      for (std::size_t i = 0; i < n; ++i) out_kinds[i] = std::uint8_t(s.node_kind[i]);
    return PAM_OK;
  });
}

pam_status pam_skeleton_get_arcs(uint32_t* out, size_t capacity, size_t* out_count,
                                 const pam_mesh* mesh) {
  return guarded("pam_skeleton_get_arcs", [&]() -> pam_status {
    const auto& arcs = PAM_NEED_MESH().mesh.structure().skeleton.arcs;
    return fill_buffer(out, capacity, out_count, arcs.size(), [&](uint32_t* p) {
      for (std::size_t i = 0; i < arcs.size(); ++i) {
        p[2 * i] = arcs[i][0];
        p[2 * i + 1] = arcs[i][1];
      }
    });
  });
}

pam_status pam_skeleton_get_vertex_nodes(uint32_t* out, size_t capacity, size_t* out_count,
                                         const pam_mesh* mesh) {
  return guarded("pam_skeleton_get_vertex_nodes", [&]() -> pam_status {
    return copy_array(out, capacity, out_count,
                      PAM_NEED_MESH().mesh.structure().skeleton.vertex_node);
  });
}

pam_status pam_skeleton_get_adjacent_loops(uint32_t* out, size_t capacity, size_t* out_count,
                                           const pam_mesh* mesh, uint32_t loop) {
  return guarded("pam_skeleton_get_adjacent_loops", [&]() -> pam_status {
    const pam::Mesh& m = PAM_NEED_MESH().mesh;
    check_loop(m, loop);
    return copy_array(out, capacity, out_count, pam::adjacent_loops(m, loop));
  });
}

pam_status pam_skeleton_get_branch(uint32_t* out_nodes, size_t node_capacity, uint32_t* out_faces,
                                   size_t face_capacity, uint32_t* out_vertices,
                                   size_t vertex_capacity, size_t* out_node_count,
                                   size_t* out_face_count, size_t* out_vertex_count,
                                   const pam_mesh* mesh, uint32_t a, uint32_t b) {
  return guarded("pam_skeleton_get_branch", [&]() -> pam_status {
    const pam::Mesh& m = PAM_NEED_MESH().mesh;
    PAM_REQUIRE(out_node_count && out_face_count && out_vertex_count,
                "a count out-pointer is NULL");
    const pam::Branch br = pam::branch_on_side(m, halfedge(m, a, b));
    *out_node_count = br.nodes.size();
    *out_face_count = br.faces.size();
    *out_vertex_count = br.vertices.size();
    check_buffers({{out_nodes, node_capacity, br.nodes.size(), "nodes"},
                   {out_faces, face_capacity, br.faces.size(), "faces"},
                   {out_vertices, vertex_capacity, br.vertices.size(), "vertices"}});
    if (out_nodes) std::copy(br.nodes.begin(), br.nodes.end(), out_nodes);
    if (out_faces) std::copy(br.faces.begin(), br.faces.end(), out_faces);
    if (out_vertices) std::copy(br.vertices.begin(), br.vertices.end(), out_vertices);
    return PAM_OK;
  });
}

pam_status pam_skeleton_get_spine_chain(uint32_t* out, size_t capacity, size_t* out_count,
                                        const pam_mesh* mesh, uint32_t vertex, uint32_t loop) {
  return guarded("pam_skeleton_get_spine_chain", [&]() -> pam_status {
    const pam::Mesh& m = PAM_NEED_MESH().mesh;
    check_vertices(m, {vertex});
    check_loop(m, loop);
    std::vector<std::uint32_t> ids;
    for (pam::VH v : pam::spine_chain(m, pam::VH(int(vertex)), loop))
      ids.push_back(std::uint32_t(v.idx()));
    return copy_array(out, capacity, out_count, ids);
  });
}

pam_status pam_skeleton_find_nearest_loop(uint32_t* out_loop, const pam_mesh* mesh,
                                          const double point[3]) {
  return guarded("pam_skeleton_find_nearest_loop", [&]() -> pam_status {
    PAM_REQUIRE(out_loop, "out_loop is NULL");
    const pam::Mesh& m = PAM_NEED_MESH().mesh;
    PAM_REQUIRE(point, "point is NULL");
    check_finite(point, 3, "point");
    *out_loop = pam::nearest_loop(m, OpenMesh::Vec3d(point[0], point[1], point[2]));
    return PAM_OK;
  });
}

}  // extern "C"
