// libpam/io — glTF 2.0 export through tinygltf, with per-region colours so a
// viewer shows the PAM structure (regions of §3).
#pragma once

#include "mesh/mesh.h"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace pam {

// A skin for the export (§5: the animation skeleton and its weights): joints
// at rest positions (world), parents listed before children, and per mesh
// vertex up to four joints with weights summing to 1.
struct GltfSkin {
  std::vector<OpenMesh::Vec3d> joint_position;
  std::vector<std::int32_t> parent;  // -1 for a root
  std::vector<std::array<std::uint32_t, 4>> joints;
  std::vector<std::array<double, 4>> weights;
};

struct GltfOptions {
  bool region_colors = true;  // COLOR_0 per region
  int binary = -1;            // -1: by extension (.glb binary), 0 text, 1 binary
  const GltfSkin* skin = nullptr;  // adds joint nodes, a skin, JOINTS_0 and WEIGHTS_0
};

// Writes one mesh node; quads are split into two triangles along the
// shorter diagonal; vertices are duplicated per region so colours are flat
// per region; normals are area-weighted per (vertex, region). Without
// region_colors, vertices are shared and normals smooth over the whole mesh.
// POSITION carries min/max; indices are uint32; the material is one-sided
// and non-metallic. With a skin, joint i becomes node 1 + i (translation
// from its parent), the skin's inverse bind matrices undo each rest
// position, and the vertex attributes carry the weights (renormalised in
// float). Throws std::invalid_argument for a skin of the wrong size or with
// a joint id out of range. Precondition: with region_colors, a labelled mesh (it
// reads structure()). Writes `<path>.partial`, then renames it over `path`.
// Throws IoError (see io/mesh_files.h) for an unknown extension when binary
// is -1, a mesh without faces, or an unwritable path. Cost O(faces).
void export_gltf(const Mesh& mesh, const std::string& path, const GltfOptions& options = {});

}  // namespace pam
