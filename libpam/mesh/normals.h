// libpam/mesh — surface normals of a PAM's faces and vertices (the branch
// tools of §6 grow new branches along the normal at the picked vertex).
#pragma once

#include "mesh/mesh.h"

namespace pam {

// Newell normal of face f (unit; zero for a degenerate face). O(face size).
OpenMesh::Vec3d face_normal(const Mesh& mesh, FH f);
// Area-weighted mean of the normals of the faces around v (unit; zero when
// they cancel). O(valence).
OpenMesh::Vec3d vertex_normal(const Mesh& mesh, VH v);

}  // namespace pam
