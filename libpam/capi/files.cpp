// libpam/capi — reading and writing files (pam.h "Files", and
// pam_mesh_load of "Editing").
#include "capi/boundary.h"

#include "convert/triangle_topology.h"
#include "io/gltf_export.h"
#include "io/mesh_files.h"
#include "ops/load_step.h"

using namespace pam::capi;

extern "C" {

void pam_gltf_options_init(pam_gltf_options* o) {
  const pam::GltfOptions d;  // the defaults, written once in libpam
  if (o)
    *o = {sizeof(*o), d.region_colors ? 1 : 0,    d.binary,
          nullptr,    d.region_materials ? 1 : 0, d.sample_animation ? 1 : 0};
}

pam_status pam_mesh_load(pam_mesh* mesh, pam_violation* violation, const char* path,
                         const pam_label_options* options) {
  return guarded("pam_mesh_load", [&]() -> pam_status {
    pam_mesh& m = PAM_NEED_MESH();
    PAM_REQUIRE(path, "path is NULL");
    const pam::LabelOptions lo = to_label_options(options);
    return with_violation(violation, [&] {
      pam::load_step(m.mesh, &m.journal, path, lo);
      return PAM_OK;
    });
  });
}

pam_status pam_triangles_read(double* out_positions, size_t vertex_capacity,
                              size_t* out_vertex_count, uint32_t* out_triangles,
                              size_t triangle_capacity, size_t* out_triangle_count,
                              const char* path) {
  return guarded("pam_triangles_read", [&]() -> pam_status {
    PAM_REQUIRE(path, "path is NULL");
    PAM_REQUIRE(out_vertex_count && out_triangle_count,
                "out_vertex_count or out_triangle_count is NULL");
    const pam::PolygonArrays polygons = pam::read_polygons(path);
    if (polygons.sizes.empty()) raise(PAM_ERR_IO, std::string("'") + path + "' holds no faces");
    fill_triangle_arrays(pam::fan_triangulation(polygons), out_positions, vertex_capacity,
                         out_vertex_count, out_triangles, triangle_capacity, out_triangle_count);
    return PAM_OK;
  });
}

pam_status pam_mesh_save(const pam_mesh* mesh, const char* path) {
  return guarded("pam_mesh_save", [&]() -> pam_status {
    const pam::Mesh& m = PAM_NEED_MESH().mesh;
    PAM_REQUIRE(path, "path is NULL");
    pam::save_mesh(m, path);
    return PAM_OK;
  });
}

pam_status pam_mesh_export_gltf(const pam_mesh* mesh, const char* path,
                                const pam_gltf_options* options) {
  return guarded("pam_mesh_export_gltf", [&]() -> pam_status {
    const pam::Mesh& m = PAM_NEED_MESH().mesh;
    PAM_REQUIRE(path, "path is NULL");
    // The skin is translated here, before anything is written, so the
    // messages name the C arguments rather than the exporter's arrays.
    const pam_gltf_options o = read_options(options);
    PAM_REQUIRE(o.binary >= -1 && o.binary <= 1, "options->binary must be -1, 0 or 1");
    pam::GltfOptions go;
    go.region_colors = o.region_colors != 0;
    go.region_materials = o.region_materials != 0;
    go.sample_animation = o.sample_animation != 0;
    go.binary = o.binary;
    pam::GltfSkin skin;
    if (o.rig) {
      const pam::Rig* rig = &o.rig->rig;
      const std::size_t nv = m.n_vertices(), rv = rig->vertex_count();
      PAM_REQUIRE(rv == nv, "options->rig was made for " + std::to_string(rv) +
                                " vertices, but the mesh has " + std::to_string(nv) +
                                "; make the rig from this mesh (pam_rig_create)");
      const std::size_t nj = rig->joint_count();
      PAM_REQUIRE(nj <= 65535, "options->rig has " + std::to_string(nj) +
                                   " joints; glTF's JOINTS_0 holds at most 65535");
      for (std::uint32_t node : rig->skeleton.joint_node)
        skin.joint_position.push_back(rig->hierarchy.position[node]);
      skin.parent = rig->skeleton.parent;
      skin.joints = rig->weights.joints;
      skin.weights = rig->weights.weights;
      skin.joint_node = rig->skeleton.joint_node;
      go.skin = &skin;
    }
    pam::export_gltf(m, path, go);
    return PAM_OK;
  });
}

}  // extern "C"
