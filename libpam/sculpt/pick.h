// libpam/sculpt — picking (§6): the visible vertex, rib loop, skeleton node
// or pole under a touch, and their plain 3D forms for scripts.
#pragma once

#include "sculpt/camera.h"
#include "sculpt/pick_index.h"

#include <cstdint>
#include <optional>

namespace pam {

// Whether vertex v is visible: the cosine between its normal and the
// direction to the eye exceeds `min_cos` (0: front-facing) and nothing lies
// between the eye and it. `index` must be synced with `mesh`. O(log F).
bool vertex_visible(const Mesh& mesh, const PickIndex& index, const Camera& camera, VH v, double min_cos = 0);

// The visible non-pole vertex whose projection is closest to (x, y), within
// `max_pixels`. When the ray through (x, y) hits the mesh the search floods
// from the hit face over the front-facing vertices within the radius
// (O(vertices under the touch)); otherwise every vertex is projected (O(V)).
// None when no visible vertex is that close.
// Throws NonFiniteError for a non-finite point.
struct VertexPick {
  std::uint32_t vertex = 0;
  double pixels = 0;  // screen distance from (x, y)
};
std::optional<VertexPick> pick_vertex(const Mesh& mesh, const PickIndex& index, const Camera& camera,
                                      double x, double y, double max_pixels);

// The ray-mesh hit under (x, y), or none. O(log F).
std::optional<RayHit> pick_surface(const Mesh& mesh, const PickIndex& index, const Camera& camera,
                                   double x, double y);

// The rib loop and skeleton node at a surface point of face `face` (the
// node of the face corner nearest `point`; the rib loop of the face's rib
// edge nearest `point`). Needs the mesh's structure (O(V) once after an
// edit, then O(face)). Throws OutOfRangeError for a bad face.
struct LoopPick {
  std::uint32_t rib_loop = 0, node = 0;
  std::uint32_t rib_edge = 0;  // the rib edge of the face nearest the point
  std::uint32_t vertex = 0;    // the face corner nearest the point
};
LoopPick loop_at(const Mesh& mesh, std::uint32_t face, const OpenMesh::Vec3d& point);

// The visible pole whose projection is closest to (x, y) within
// `max_pixels`, or none. O(poles · log F).
std::optional<VertexPick> pick_pole(const Mesh& mesh, const PickIndex& index, const Camera& camera,
                                    double x, double y, double max_pixels);

// 3D forms: the vertex (poles excluded, or poles only) nearest a point.
// None on a mesh with no such vertex. O(V) / O(poles).
std::optional<std::uint32_t> nearest_vertex(const Mesh& mesh, const OpenMesh::Vec3d& p);
std::optional<std::uint32_t> nearest_pole(const Mesh& mesh, const OpenMesh::Vec3d& p);

// Whether v is a pole (only spine edges at it). O(valence).
bool is_pole(const Mesh& mesh, VH v);

}  // namespace pam
