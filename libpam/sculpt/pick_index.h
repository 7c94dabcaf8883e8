// libpam/sculpt — the spatial index behind picking (§6: every tool starts by
// mapping a touch to the mesh): a bounding-volume hierarchy over the faces.
#pragma once

#include "mesh/mesh.h"
#include "sculpt/camera.h"

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

namespace pam {

// Where a ray meets the mesh: the face, the distance along the ray, the
// point, and the weights of the face's corners (in the order of
// pam_mesh_get_faces; they sum to 1, and a quad's hit has weight on
// the three corners of the triangle of its split that was hit).
struct RayHit {
  std::uint32_t face = 0;
  double t = 0;
  OpenMesh::Vec3d point;
  std::array<std::uint32_t, 4> corners{};
  std::array<double, 4> weights{};
  std::uint32_t corner_count = 0;
};

// A BVH over the faces (each fanned into triangles). It follows the mesh it
// is synced with: after a connectivity change it is rebuilt, after vertex
// moves only its boxes are refitted, and otherwise a query costs
// O(log F). The index is a cache: it never changes the mesh.
class PickIndex {
 public:
  // Bring the index up to date with `mesh` (it compares the mesh's change
  // counters): O(F log F) after a connectivity change, O(F) after moves,
  // O(1) otherwise.
  void sync(const Mesh& mesh);
  // The nearest hit along `ray` (t > 0) on the mesh last synced, or none.
  // Back faces count (they occlude). O(log F) typically.
  std::optional<RayHit> cast(const Mesh& mesh, const Ray& ray) const;
  // Whether anything lies on the segment from `from` to `to` (exclusive of
  // small end gaps): the occlusion test of visible-vertex picking.
  bool occluded(const Mesh& mesh, const OpenMesh::Vec3d& from, const OpenMesh::Vec3d& to) const;
  std::size_t rebuilds() const { return rebuilds_; }
  std::size_t refits() const { return refits_; }

 private:
  struct Node {
    OpenMesh::Vec3d lo, hi;
    std::uint32_t first = 0, count = 0;  // leaf: faces [first, first + count)
    std::uint32_t left = 0;              // inner: children left, left + 1
  };
  void build(const Mesh& mesh);
  void refit(const Mesh& mesh);
  template <class Visit>
  void traverse(const Ray& ray, double t_max, Visit&& visit) const;
  std::vector<Node> nodes_;
  std::vector<std::uint32_t> order_;          // face ids in leaf order
  std::vector<std::uint32_t> corner_start_;   // per face, into corners_ (F + 1 entries)
  std::vector<std::uint32_t> corners_;
  const Mesh* mesh_ = nullptr;
  std::uint64_t revision_ = ~std::uint64_t(0), topology_revision_ = ~std::uint64_t(0);
  std::size_t rebuilds_ = 0, refits_ = 0;
};

}  // namespace pam
