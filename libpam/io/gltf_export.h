// libpam/io — glTF 2.0 export through tinygltf, with per-region colours so a
// viewer shows the PAM structure (regions of §3).
#pragma once

#include "mesh/mesh.h"

#include <string>

namespace pam {

struct GltfOptions {
  bool region_colors = true;  // COLOR_0 per region
  int binary = -1;            // -1: by extension (.glb binary), 0 text, 1 binary
};

// Writes one mesh node; quads are split into two triangles along the
// shorter diagonal; vertices are duplicated per region so colours are flat
// per region; normals are area-weighted per (vertex, region). Throws IoError
// (see io/mesh_files.h). Cost O(faces).
void export_gltf(const Mesh& mesh, const std::string& path, const GltfOptions& options = {});

}  // namespace pam
