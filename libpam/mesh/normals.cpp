// libpam/mesh — face and vertex normals.
#include "mesh/normals.h"

namespace pam {
namespace {

// Newell's vector: twice the area times the unit normal for planar faces.
OpenMesh::Vec3d newell(const PolyMesh& m, FH f) {
  OpenMesh::Vec3d n(0, 0, 0);
  for (HH h : m.fh_range(f)) {
    const auto& a = m.point(m.from_vertex_handle(h));
    const auto& b = m.point(m.to_vertex_handle(h));
    n += OpenMesh::Vec3d((a[1] - b[1]) * (a[2] + b[2]), (a[2] - b[2]) * (a[0] + b[0]),
                         (a[0] - b[0]) * (a[1] + b[1]));
  }
  return n;
}

OpenMesh::Vec3d unit(const OpenMesh::Vec3d& v) {
  const double len = v.norm();
  return len > 0 ? v / len : OpenMesh::Vec3d(0, 0, 0);
}

}  // namespace

OpenMesh::Vec3d face_normal(const Mesh& mesh, FH f) { return unit(newell(mesh.poly(), f)); }

OpenMesh::Vec3d vertex_normal(const Mesh& mesh, VH v) {
  const PolyMesh& m = mesh.poly();
  OpenMesh::Vec3d n(0, 0, 0);
  for (FH f : m.vf_range(v)) n += newell(m, f);
  return unit(n);
}

}  // namespace pam
