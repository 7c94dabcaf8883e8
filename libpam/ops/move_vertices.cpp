// libpam/ops — vertex moves (see move_vertices.h).
#include "ops/move_vertices.h"

#include "mesh/errors.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace pam {

void set_positions(Mesh& pam, Journal* journal, std::span<const std::uint32_t> ids,
                   std::span<const double> positions) {
  const std::size_t nv = pam.n_vertices();
  const std::size_t count = ids.empty() ? nv : ids.size();
  if (positions.size() != 3 * count)
    throw std::invalid_argument("positions holds " + std::to_string(positions.size()) +
                                " values for " + std::to_string(count) + " vertices");
  // Check everything before touching the mesh (transaction).
  for (std::size_t i = 0; i < count; ++i) {
    if (!ids.empty() && ids[i] >= nv)
      throw OutOfRangeError("ids[" + std::to_string(i) + "] = " + std::to_string(ids[i]) +
                            " out of range (" + std::to_string(nv) + " vertices)");
    for (std::size_t c = 0; c < 3; ++c)
      if (!std::isfinite(positions[3 * i + c]))
        throw NonFiniteError("positions[" + std::to_string(3 * i + c) + "] (vertex " +
                             std::to_string(ids.empty() ? i : ids[i]) + ") is not finite");
  }
  if (count == 0) return;
  if (journal)
    journal->record_move(pam, "set positions", std::vector<std::uint32_t>(ids.begin(), ids.end()));
  for (std::size_t i = 0; i < count; ++i)
    pam.set_point(VH(int(ids.empty() ? i : ids[i])),
                  OpenMesh::Vec3d(positions[3 * i], positions[3 * i + 1], positions[3 * i + 2]));
}

bool affine_invertible(const std::array<double, 16>& A) {
  double rows[3][3];
  for (int r = 0; r < 3; ++r) {
    // Divide by the largest entry first so the norm can neither overflow
    // (1e200^2) nor underflow (1e-200^2).
    double scale = 0;
    for (int c = 0; c < 3; ++c) {
      if (!std::isfinite(A[4 * r + c])) return false;
      scale = std::max(scale, std::abs(A[4 * r + c]));
    }
    if (scale == 0) return false;
    double norm = 0;
    for (int c = 0; c < 3; ++c) {
      rows[r][c] = A[4 * r + c] / scale;
      norm += rows[r][c] * rows[r][c];
    }
    norm = std::sqrt(norm);
    for (int c = 0; c < 3; ++c) rows[r][c] /= norm;
  }
  const double det = rows[0][0] * (rows[1][1] * rows[2][2] - rows[1][2] * rows[2][1]) -
                     rows[0][1] * (rows[1][0] * rows[2][2] - rows[1][2] * rows[2][0]) +
                     rows[0][2] * (rows[1][0] * rows[2][1] - rows[1][1] * rows[2][0]);
  // Unit rows: the determinant's rounding error is a few ulps of 1.
  return std::abs(det) > 8 * std::numeric_limits<double>::epsilon();
}

void transform(Mesh& pam, Journal* journal, const std::array<double, 16>& A) {
  for (std::size_t i = 0; i < 16; ++i)
    if (!std::isfinite(A[i]))
      throw NonFiniteError("matrix[" + std::to_string(i) + "] is not finite");
  if (!(A[12] == 0 && A[13] == 0 && A[14] == 0 && A[15] == 1))
    throw std::invalid_argument("the last row of an affine matrix must be 0 0 0 1");
  if (!affine_invertible(A)) throw std::invalid_argument("the linear part is singular");
  const std::size_t nv = pam.n_vertices();
  // Every result is checked finite before anything is recorded.
  std::vector<OpenMesh::Vec3d> next(nv);
  const auto* p = pam.poly().points();
  for (std::size_t i = 0; i < nv; ++i) {
    for (std::size_t r = 0; r < 3; ++r)
      next[i][int(r)] = A[4 * r] * p[i][0] + A[4 * r + 1] * p[i][1] + A[4 * r + 2] * p[i][2] +
                        A[4 * r + 3];
    if (!std::isfinite(next[i][0]) || !std::isfinite(next[i][1]) || !std::isfinite(next[i][2]))
      throw NonFiniteError("the transform overflows at vertex " + std::to_string(i));
  }
  if (journal) journal->record_move(pam, "transform", {});
  for (std::size_t i = 0; i < nv; ++i) pam.set_point(VH(int(i)), next[i]);
}

}  // namespace pam
