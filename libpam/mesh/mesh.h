// libpam/mesh — pam::Mesh: an OpenMesh PolyMesh with rib/spine edge labels,
// and the derived PAM structure of §3 (poles, regions, co-regions, rib loops,
// the line skeleton), cached until the next change.
#pragma once

#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

namespace pam {

struct MeshTraits : OpenMesh::DefaultTraits {
  using Point = OpenMesh::Vec3d;
  using Normal = OpenMesh::Vec3d;
  VertexAttributes(OpenMesh::Attributes::None);
  HalfedgeAttributes(OpenMesh::Attributes::PrevHalfedge);
  EdgeAttributes(OpenMesh::Attributes::None);
  FaceAttributes(OpenMesh::Attributes::None);
};
using PolyMesh = OpenMesh::PolyMesh_ArrayKernelT<MeshTraits>;
using VH = OpenMesh::VertexHandle;
using EH = OpenMesh::EdgeHandle;
using HH = OpenMesh::HalfedgeHandle;
using FH = OpenMesh::FaceHandle;

// §3: rib edges bound regions, spine edges run in the generator direction.
enum class EdgeKind : std::uint8_t { Rib = 0, Spine = 1, Unlabelled = 2 };
enum class RegionKind : std::uint8_t { Polar = 0, Annular = 1 };
enum class NodeKind : std::uint8_t { Pole = 0, Loop = 1, Junction = 2 };

// The line skeleton of §3: nodes are connected rib-edge sets (rib loops,
// possibly complex at a junction, Figure 4d) and poles; arcs join the two
// nodes on the sides of each region.
struct Skeleton {
  std::vector<NodeKind> node_kind;               // rib loops first, then poles
  std::vector<std::uint32_t> node_vertex_count;  // |V| of each node
  std::vector<std::uint32_t> vertex_node;        // node of every vertex
  std::vector<std::array<std::uint32_t, 2>> arcs;  // arc i = region i, smaller node first
  std::size_t node_count() const { return node_kind.size(); }
  // Degree of every node (a self-loop arc counts twice). O(nodes + arcs).
  std::vector<std::uint32_t> degrees() const;
};

// Derived structure; valid for one topology/label state (see Mesh::structure).
struct Structure {
  std::vector<std::uint32_t> poles;         // vertex ids, ascending
  std::vector<std::uint32_t> face_region;   // region of every face
  std::vector<RegionKind> region_kind;
  std::vector<std::uint32_t> face_coregion;  // co-region of every face
  std::uint32_t coregion_count = 0;
  std::vector<std::int32_t> edge_rib_loop;  // rib loop of every edge, -1 for spines
  std::uint32_t rib_loop_count = 0;
  Skeleton skeleton;
};

class Mesh {
 public:
  Mesh();
  Mesh(const Mesh& other);
  Mesh& operator=(const Mesh& other);
  Mesh(Mesh&&) noexcept;
  Mesh& operator=(Mesh&&) noexcept;
  ~Mesh();

  PolyMesh& poly() { return mesh_; }
  const PolyMesh& poly() const { return mesh_; }

  std::size_t n_vertices() const { return mesh_.n_vertices(); }
  std::size_t n_edges() const { return mesh_.n_edges(); }
  std::size_t n_faces() const { return mesh_.n_faces(); }

  EdgeKind kind(EH e) const { return mesh_.property(kind_, e); }
  EdgeKind kind(HH h) const { return kind(mesh_.edge_handle(h)); }
  bool is_rib(EH e) const { return kind(e) == EdgeKind::Rib; }
  bool is_spine(EH e) const { return kind(e) == EdgeKind::Spine; }
  // Set one label; drops the cached structure.
  void set_kind(EH e, EdgeKind k) {
    mesh_.property(kind_, e) = k;
    topology_changed();
  }
  // Raw access for bulk labelling; call topology_changed() afterwards.
  EdgeKind* kinds_data() { return mesh_.property(kind_).data_vector().data(); }
  // Labels indexed by edge id (hot loops: an edge's id is its halfedge's id / 2).
  const EdgeKind* kinds() const { return mesh_.property(kind_).data_vector().data(); }

  const OpenMesh::Vec3d& point(VH v) const { return mesh_.point(v); }
  // Moves one vertex; keeps the cached structure (it depends on connectivity only).
  void set_point(VH v, const OpenMesh::Vec3d& p) {
    mesh_.set_point(v, p);
    ++revision_;
  }
  // Call after writing positions through poly() without a topology change.
  void positions_changed() { ++revision_; }

  // The derived structure, computed on first use after a topology or label
  // change (O(n)), then O(1). Throws std::logic_error if the mesh is not
  // labelled; callers validate first.
  const Structure& structure() const;
  bool has_structure() const { return static_cast<bool>(structure_); }
  // Call after any connectivity or label change.
  void topology_changed() {
    structure_.reset();
    ++revision_;
    ++topology_revision_;
  }

  // Change counters for caches outside the mesh (the picking index of
  // libpam/sculpt): `revision` grows with every position, label or
  // connectivity change made through this class, `topology_revision` with
  // every connectivity or label change. Assignment moves both past the
  // values either side had, so a cache never mistakes a replaced mesh for
  // the one it saw. O(1).
  std::uint64_t revision() const { return revision_; }
  std::uint64_t topology_revision() const { return topology_revision_; }

  // Barycentres of the skeleton nodes' vertices (double[3*nodes]). O(V).
  std::vector<OpenMesh::Vec3d> node_positions() const;

  // Heap bytes held (for journal budgets); an estimate within a few percent.
  std::size_t memory_bytes() const;

 private:
  PolyMesh mesh_;
  OpenMesh::EPropHandleT<EdgeKind> kind_;
  mutable std::shared_ptr<const Structure> structure_;
  std::uint64_t revision_ = 0, topology_revision_ = 0;
};

// Vertex positions as one flat array (x0,y0,z0,...).
std::vector<double> flat_positions(const Mesh& mesh);
// Faces as sizes + flat indices (in face order, starting at the face's halfedge).
void face_arrays(const Mesh& mesh, std::vector<std::uint32_t>& sizes,
                 std::vector<std::uint32_t>& indices);

}  // namespace pam
