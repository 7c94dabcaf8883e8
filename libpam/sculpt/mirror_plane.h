// libpam/sculpt — mirror mode (beyond the paper; its §8 asks for tools that
// exploit skeletal symmetry): a tool applied at a place is also applied at
// the place's reflection across a plane, in the same undo step.
#pragma once

#include "mesh/mesh.h"

#include <cmath>
#include <stdexcept>

namespace pam {

struct MirrorPlane {
  OpenMesh::Vec3d point{0, 0, 0};
  OpenMesh::Vec3d normal{1, 0, 0};  // need not be unit; must not be zero
};

// The plane with a unit normal; throws std::invalid_argument for a zero or
// non-finite normal or point. O(1).
inline MirrorPlane checked_plane(const MirrorPlane& p) {
  const double len = p.normal.norm();
  for (int a = 0; a < 3; ++a)
    if (!std::isfinite(p.point[a]) || !std::isfinite(p.normal[a]))
      throw std::invalid_argument("the mirror plane is not finite");
  if (!(len > 0)) throw std::invalid_argument("the mirror plane's normal is zero");
  return MirrorPlane{p.point, p.normal / len};
}

// Reflection of a point / a direction across a plane with a unit normal.
inline OpenMesh::Vec3d reflect_point(const MirrorPlane& p, const OpenMesh::Vec3d& x) {
  return x - 2 * OpenMesh::dot(x - p.point, p.normal) * p.normal;
}
inline OpenMesh::Vec3d reflect_vector(const MirrorPlane& p, const OpenMesh::Vec3d& v) {
  return v - 2 * OpenMesh::dot(v, p.normal) * p.normal;
}

}  // namespace pam
