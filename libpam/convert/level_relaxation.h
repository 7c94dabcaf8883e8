// libpam/convert — levels evened out between the critical values of f (§4,
// §8).
//
// Levels inserted to part two critical points one slice apart (halving a
// band until they are parted) or where the PAM strays from the input (the
// error-driven slicing) leave bands far thinner than their neighbours: a
// band of a tenth of the spacing makes quads ten times wider than tall,
// and the small shifts of their corners along the curves then fold them
// against their neighbours. A band's topology only changes when a level
// crosses a critical value of f (a vertex whose link runs above and below
// it other than once, Banchoff), so the levels can be moved towards even
// spacing, each within its own critical interval, without changing any
// band's kind: the thin bands widen at the expense of their neighbours.
#pragma once

#include "convert/scalar_field.h"

#include <Eigen/Core>

#include <utility>
#include <vector>

namespace pam {

// The values of f at its critical vertices (extrema and saddles: the link
// of the vertex changes between above and below f(v) other than twice),
// ascending. Preconditions: a closed mesh, f one finite value per vertex,
// distinct on the edges (distinct_values). Changes nothing. O(m + c log c)
// for m triangles and c critical vertices. No errors.
std::vector<double> critical_values(const TriangleMesh& mesh, const Eigen::VectorXd& f);

// Move `levels` (ascending, distinct, strictly inside (lo, hi)) towards
// even spacing measured against `reference` (the levels as first placed,
// ascending, evenly spaced on the surface): `iterations` Jacobi steps of
// averaging each inner level with its neighbours, each level kept in the
// middle half of its interval between consecutive `critical` values (or
// where it was, if outside). Levels that would move by less than a
// hundredth of the reference spacing are left as they were (bit for bit).
// Returns the ranges of f whose slicing changed (around each moved level).
// Cost O(levels * (iterations + log reference + log critical)). No errors.
std::vector<std::pair<double, double>> relax_levels(std::vector<double>& levels,
                                                    const std::vector<double>& reference, double lo,
                                                    double hi, const std::vector<double>& critical,
                                                    int iterations);

}  // namespace pam
