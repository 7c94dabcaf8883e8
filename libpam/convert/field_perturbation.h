// libpam/convert — making a field's values distinct before slicing (§4).
//
// The half-open rule keeps vertices off the level curves, but two critical
// vertices with the same value (a flat sole under a coordinate field, equal
// constraint values) cannot be separated by any level, and a flat region
// holds many extrema at once. A perturbation far below the smallest gap
// between distinct values breaks every tie — first by a generic linear
// function of position (so a flat planar patch gets one extremum, on its
// rim), then, for what is still tied, by vertex id — without reordering
// values that differ (a symbolic perturbation made concrete).
#pragma once

#include "convert/scalar_field.h"

#include <Eigen/Core>

namespace pam {

// f with all values distinct and the order of distinct values kept.
// O(n log n).
Eigen::VectorXd distinct_values(const TriangleMesh& mesh, const Eigen::VectorXd& f);

}  // namespace pam
