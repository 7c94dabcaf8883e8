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
// per region; normals are area-weighted per (vertex, region). Without
// region_colors, vertices are shared and normals smooth over the whole mesh.
// POSITION carries min/max; indices are uint32; the material is one-sided
// and non-metallic. Precondition: with region_colors, a labelled mesh (it
// reads structure()). Writes `<path>.partial`, then renames it over `path`.
// Throws IoError (see io/mesh_files.h) for an unknown extension when binary
// is -1, a mesh without faces, or an unwritable path. Cost O(faces).
void export_gltf(const Mesh& mesh, const std::string& path, const GltfOptions& options = {});

}  // namespace pam
