// libpam/io — what a viewer draws of a PAM: its faces as triangles, smooth
// vertex normals and the skeleton-node colours that show the §3 structure
// (rib loops as colour bands, poles paler). The glTF export and the C ABI's
// render buffer share these, so a file and a live view look the same.
#pragma once

#include "mesh/mesh.h"

#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace pam {

// The colour of skeleton node or region `id` of `kind` (linear RGB in
// [0, 1], the values glTF vertex colours are defined in): hue id/phi (mod
// 1), so consecutive ids land far apart on the colour wheel; polar (poles,
// caps) paler than annular (rib loops, rings). O(1).
std::array<float, 3> region_color(std::uint32_t id, RegionKind kind);

// The colour of every skeleton node (a pole's polar, a rib loop's or
// junction's annular), indexed by node id; a vertex's colour is that of
// skeleton.vertex_node[v]. O(nodes).
std::vector<std::array<float, 3>> node_colors(const Skeleton& skeleton);

// Appends the triangles of one face (corner ids and their points, in face
// order): a quad split along its shorter diagonal (0-2 on a tie), a
// triangle as is, a larger polygon (never in a PAM) as a fan. O(face size).
void append_face_triangles(std::span<const std::uint32_t> corners, std::span<const OpenMesh::Vec3d> points,
                           std::vector<std::uint32_t>& out);

// Every face's triangles, in face order (3 ids each). O(F).
std::vector<std::uint32_t> render_triangles(const Mesh& mesh);

// Every vertex's unit area-weighted normal (the mean of its faces' Newell
// normals); +z for a vertex whose faces have no area. O(V + F).
std::vector<OpenMesh::Vec3d> render_normals(const Mesh& mesh);

}  // namespace pam
