// libpam/convert — where the slices go (§4 "Initially, the user specifies
// into how many levels the shape should be divided").
//
// Equal steps in f (the paper) crowd the curves where f is steep — around a
// point constraint a harmonic field grows like log r — and leave long gaps
// where it is flat. Surface spacing instead places the levels at equal
// steps of the mean distance across the surface between consecutive curves,
// D(c) = ∫ dA(c) / Λ(c) (the area between two levels over the length of the
// level set, by the coarea formula), so the slices sit evenly on the shape.
#pragma once

#include "convert/scalar_field.h"

#include <Eigen/Core>

#include <vector>

namespace pam {

enum class LevelSpacing { Surface, Field };

// `count` level values strictly inside (min f, max f), ascending, distinct,
// never equal to a vertex value. `mean_spacing` receives the mean distance
// on the surface between consecutive levels. O(m + count) for m triangles.
std::vector<double> place_levels(const TriangleMesh& mesh, const Eigen::VectorXd& f, std::uint32_t count,
                                 LevelSpacing spacing, double* mean_spacing = nullptr);

}  // namespace pam
