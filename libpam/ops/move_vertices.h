// libpam/ops — vertex moves: setting positions and affine transforms. They
// change positions only (never connectivity, labels or ids) and journal
// themselves as one move step (the moved ids and old positions), like every
// other op.
#pragma once

#include "journal/journal.h"
#include "mesh/mesh.h"

#include <array>
#include <cstdint>
#include <span>

namespace pam {

// Move vertex ids[i] to positions[3i..3i+2]; empty `ids` moves every vertex
// (then positions holds 3 per vertex). Everything is checked before the
// mesh changes: throws std::invalid_argument (sizes), OutOfRangeError (an id)
// or NonFiniteError (a coordinate). One journal step if `journal` is not
// NULL and something moves. Cost O(count).
void set_positions(Mesh& pam, Journal* journal, std::span<const std::uint32_t> ids,
                   std::span<const double> positions);

// Whether the linear part of a row-major 4x4 affine matrix is invertible,
// by a test that does not depend on the matrix's scale: the determinant of
// the rows each normalised to unit length (|det| <= 1 by Hadamard's
// inequality, 0 for a singular matrix) against a few rounding errors. A
// uniform or per-axis scale by 1e200 or 1e-101 is as invertible as the
// identity. False for a zero row or non-finite entries. O(1).
bool affine_invertible(const std::array<double, 16>& matrix);

// Apply p' = A p + t (row-major 4x4, last row 0 0 0 1, finite, invertible
// linear part) to every vertex. Throws NonFiniteError (an entry, or a
// result that overflows) or std::invalid_argument (last row, singular);
// the mesh is then unchanged. One journal step. Cost O(vertices).
void transform(Mesh& pam, Journal* journal, const std::array<double, 16>& matrix);

}  // namespace pam
