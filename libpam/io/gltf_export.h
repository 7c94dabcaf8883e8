// libpam/io — glTF 2.0 export through tinygltf: one connected mesh coloured
// by its skeleton nodes (optionally one material per region, §3), so a
// viewer shows the PAM structure and a DCC tool imports one closed surface.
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
  // Optional: the line-skeleton node of each joint (Mesh::skeleton
  // numbering), which names the joint nodes after what they are
  // ("root_loop12", "junction3", "pole40"); empty names them "joint<i>".
  std::vector<std::uint32_t> joint_node;
};

struct GltfOptions {
  bool region_colors = true;       // COLOR_0: each vertex the colour of its skeleton node
  bool region_materials = false;   // one primitive and material per region, one vertex set
  bool sample_animation = false;   // with a skin: "bend_<joint>", one joint bent 40° and back
  int binary = -1;                 // -1: by extension (.glb binary), 0 text, 1 binary
  const GltfSkin* skin = nullptr;  // adds joint nodes, a skin, JOINTS_0 and WEIGHTS_0
};

// Writes one mesh node over one vertex set: glTF vertex i is mesh vertex i,
// normals are area-weighted and smooth over the whole mesh, so the surface
// imports connected and closed (Blender: one piece without open edges).
// With region_colors, COLOR_0 gives each vertex the colour of its skeleton
// node (rib loops saturated, poles paler; hue by node id), so the rib loops
// show as bands and each region as the blend of its two nodes. With
// region_materials every region is its own triangle primitive with its own
// material ("annular_region<r>" / "polar_region<r>", base colour by region
// id), all primitives sharing the one set of vertex accessors (viewers that
// keep accessors shared show one surface; Blender's importer splits
// primitives unless its "merge vertices" option is on); otherwise one
// primitive holds every face. Quads are split into two triangles along the
// shorter diagonal; triangles keep face order within a primitive. POSITION
// carries min/max; indices are uint32; materials are one-sided and
// non-metallic. With a skin, joint i becomes node 1 + i (translation from
// its parent, named by GltfSkin::joint_node), the skin's inverse bind
// matrices undo each rest position, and the vertex attributes carry the
// weights (renormalised in float); with sample_animation also a 2 s
// animation "bend_<joint name>" rotating the parent of the first leaf
// (the leaf itself when its parent is the root) by 40° about an axis
// across its bone and back (keys at 0, 1 and 2 s, linear). Throws
// std::invalid_argument for a skin
// of the wrong size, a joint id out of range or a parent after its joint
// (nothing written). Precondition: a labelled mesh when region_colors,
// region_materials or joint_node is set (it reads structure()). Writes
// `<path>.partial`, then renames it over `path`. Throws IoError (see
// io/mesh_files.h) for an unknown extension when binary is -1, a mesh
// without faces, or an unwritable path. Cost O(faces).
void export_gltf(const Mesh& mesh, const std::string& path, const GltfOptions& options = {});

}  // namespace pam
