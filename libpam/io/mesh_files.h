// libpam/io — OBJ, PLY and OFF through OpenMesh's IO, keeping triangles and
// quads; labels are recomputed on load (§3).
#pragma once

#include "mesh/build_mesh.h"
#include "mesh/label.h"
#include "mesh/mesh.h"

#include <stdexcept>
#include <string>

namespace pam {

// Missing/unreadable/unwritable file or unsupported extension (PAM_ERR_IO).
struct IoError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Read a polygon mesh (.obj, .ply, .off; extension case-insensitive) as
// arrays, faces and vertices in file order. Throws IoError. Cost O(file).
PolygonArrays read_polygons(const std::string& path);

// read_polygons + build_pam. Throws IoError or build_pam's errors.
Mesh load_mesh(const std::string& path, const LabelOptions& options = {});

// Write .obj, .ply or .off with double precision. Throws IoError.
void save_mesh(const Mesh& mesh, const std::string& path);

}  // namespace pam
