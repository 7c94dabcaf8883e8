// libpam/mesh — a closed triangle mesh as arrays: the input of the
// conversion (§4), the source of refit (§5) and the built-in examples.
#pragma once

#include <Eigen/Core>

namespace pam {

struct TriangleMesh {
  Eigen::MatrixX3d positions;  // n x 3
  Eigen::MatrixX3i triangles;  // m x 3, counter-clockwise from outside
};

}  // namespace pam
