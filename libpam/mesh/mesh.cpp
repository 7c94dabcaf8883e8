// libpam/mesh — pam::Mesh storage, the cached derived structure, array views.
#include "mesh/mesh.h"

#include "mesh/structure.h"

#include <algorithm>
#include <stdexcept>

namespace pam {

Mesh::Mesh() { mesh_.add_property(kind_, "pam:edge_kind"); }
// OpenMesh copies custom properties in order, so kind_ stays valid in copies.
Mesh::Mesh(const Mesh& other)
    : mesh_(other.mesh_),
      kind_(other.kind_),
      structure_(other.structure_),
      revision_(other.revision_),
      topology_revision_(other.topology_revision_) {}
Mesh& Mesh::operator=(const Mesh& other) {
  if (this != &other) {
    mesh_ = other.mesh_;
    kind_ = other.kind_;
    structure_ = other.structure_;
    revision_ = std::max(revision_, other.revision_) + 1;
    topology_revision_ = std::max(topology_revision_, other.topology_revision_) + 1;
  }
  return *this;
}
Mesh::Mesh(Mesh&& other) noexcept = default;
Mesh& Mesh::operator=(Mesh&& other) noexcept {
  if (this != &other) {
    mesh_ = std::move(other.mesh_);
    kind_ = other.kind_;
    structure_ = std::move(other.structure_);
    revision_ = std::max(revision_, other.revision_) + 1;
    topology_revision_ = std::max(topology_revision_, other.topology_revision_) + 1;
  }
  return *this;
}
Mesh::~Mesh() = default;

const Structure& Mesh::structure() const {
  if (!structure_) {
    const EdgeKind* k = mesh_.property(kind_).data_vector().data();
    for (std::size_t e = 0; e < mesh_.n_edges(); ++e)
      if (k[e] == EdgeKind::Unlabelled)
        throw std::logic_error("pam::Mesh::structure: edge " + std::to_string(e) +
                               " is unlabelled");
    structure_ = std::make_shared<const Structure>(compute_structure(*this));
  }
  return *structure_;
}

std::vector<OpenMesh::Vec3d> Mesh::node_positions() const {
  const Skeleton& s = structure().skeleton;
  std::vector<OpenMesh::Vec3d> pos(s.node_count(), OpenMesh::Vec3d(0, 0, 0));
  const auto& pts = mesh_.points();
  for (std::size_t v = 0; v < s.vertex_node.size(); ++v) pos[s.vertex_node[v]] += pts[v];
  for (std::size_t n = 0; n < pos.size(); ++n)
    if (s.node_vertex_count[n] > 0) pos[n] /= double(s.node_vertex_count[n]);
  return pos;
}

std::size_t Mesh::memory_bytes() const {
  // Per element: OpenMesh connectivity records plus our properties.
  const std::size_t v = mesh_.n_vertices(), e = mesh_.n_edges(), f = mesh_.n_faces();
  std::size_t bytes = sizeof(*this) + v * (sizeof(OpenMesh::Vec3d) + 4 + 4) +
                      e * (2 * 16 + 1 + 4) + f * (4 + 4);
  if (structure_) bytes += f * 8 + e * 4 + v * 4;
  return bytes;
}

std::vector<std::uint32_t> Skeleton::degrees() const {
  std::vector<std::uint32_t> d(node_count(), 0);
  for (const auto& a : arcs) {
    ++d[a[0]];
    ++d[a[1]];
  }
  return d;
}

std::vector<double> flat_positions(const Mesh& mesh) {
  std::vector<double> out(3 * mesh.n_vertices());
  const auto* p = mesh.poly().points();
  for (std::size_t i = 0; i < mesh.n_vertices(); ++i)
    for (int c = 0; c < 3; ++c) out[3 * i + c] = p[i][c];
  return out;
}

void face_arrays(const Mesh& mesh, std::vector<std::uint32_t>& sizes,
                 std::vector<std::uint32_t>& indices) {
  const PolyMesh& m = mesh.poly();
  sizes.clear();
  indices.clear();
  sizes.reserve(m.n_faces());
  indices.reserve(4 * m.n_faces());
  for (FH f : m.faces()) {
    std::uint32_t n = 0;
    for (VH v : m.fv_range(f)) {
      indices.push_back(static_cast<std::uint32_t>(v.idx()));
      ++n;
    }
    sizes.push_back(n);
  }
}

}  // namespace pam
