// Shared helpers of the §6 mirror-mode tests: a mesh symmetric across the
// plane x = 0 and the check that positions are mirror-symmetric.
#pragma once

#include "mesh/fixtures.h"
#include "mesh/mesh.h"

#include <cmath>
#include <cstdint>
#include <vector>

namespace pam::test {

// The capsule of 21 loops (radius 1, length 12) turned to lie along x:
// (x, y, z) -> (z, y, -x), a rotation, so it stays a valid PAM and its
// loops at x and -x mirror each other across x = 0.
inline Mesh capsule_along_x(std::uint32_t spines = 24) {
  Mesh m = make_capsule(21, spines, 1.0, 12.0);
  for (VH v : m.poly().vertices()) {
    const OpenMesh::Vec3d p = m.point(v);
    m.set_point(v, OpenMesh::Vec3d(p[2], p[1], -p[0]));
  }
  return m;
}

// For every vertex, the vertex nearest its reflection across x = 0 (O(V²):
// small test meshes only).
inline std::vector<std::uint32_t> mirror_partners(const Mesh& m) {
  std::vector<std::uint32_t> partner(m.n_vertices());
  for (VH v : m.poly().vertices()) {
    OpenMesh::Vec3d r = m.point(v);
    r[0] = -r[0];
    double best = 1e300;
    for (VH w : m.poly().vertices())
      if (const double d = (m.point(w) - r).sqrnorm(); d < best) best = d, partner[v.idx()] = std::uint32_t(w.idx());
  }
  return partner;
}

// The largest |p(partner(v)) − reflection of p(v)| over the vertices.
inline double mirror_asymmetry(const Mesh& m, const std::vector<std::uint32_t>& partner) {
  double worst = 0;
  for (VH v : m.poly().vertices()) {
    OpenMesh::Vec3d r = m.point(v);
    r[0] = -r[0];
    worst = std::max(worst, (m.point(VH(int(partner[v.idx()]))) - r).norm());
  }
  return worst;
}

}  // namespace pam::test
