// libpam/convert — unused vertices dropped (unused_vertices.h).
#include "convert/unused_vertices.h"

namespace pam {

CompactedTriangles drop_unused_vertices(const TriangleMesh& mesh) {
  CompactedTriangles out;
  const Eigen::Index nv = mesh.positions.rows(), nt = mesh.triangles.rows();
  std::vector<char> used(std::size_t(nv), 0);
  for (Eigen::Index t = 0; t < nt; ++t)
    for (int c = 0; c < 3; ++c) {
      const int v = mesh.triangles(t, c);
      if (v >= 0 && v < nv) used[std::size_t(v)] = 1;
    }
  out.mesh_vertex.assign(std::size_t(nv), -1);
  for (Eigen::Index v = 0; v < nv; ++v)
    if (used[std::size_t(v)]) {
      out.mesh_vertex[std::size_t(v)] = std::int64_t(out.input_vertex.size());
      out.input_vertex.push_back(std::uint32_t(v));
    }
  out.dropped = std::uint32_t(std::size_t(nv) - out.input_vertex.size());
  if (out.dropped == 0) {
    out.mesh = mesh;
    return out;
  }
  out.mesh.positions.resize(Eigen::Index(out.input_vertex.size()), 3);
  for (std::size_t i = 0; i < out.input_vertex.size(); ++i)
    out.mesh.positions.row(Eigen::Index(i)) = mesh.positions.row(Eigen::Index(out.input_vertex[i]));
  out.mesh.triangles.resize(nt, 3);
  for (Eigen::Index t = 0; t < nt; ++t)
    for (int c = 0; c < 3; ++c) {
      const int v = mesh.triangles(t, c);
      out.mesh.triangles(t, c) = v >= 0 && v < nv ? int(out.mesh_vertex[std::size_t(v)]) : v;
    }
  return out;
}

}  // namespace pam
