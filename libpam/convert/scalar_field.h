// libpam/convert — scalar fields on a triangle mesh for the conversion of
// §4: the harmonic function Δf = 0 with mean-value weights (Floater 2003;
// the paper, §4 "Scalar Field Generation", prefers them to cotangent weights
// because they never turn negative) from vertex and loop constraints, solved
// with Eigen's sparse LU (small and medium meshes) or algebraic multigrid
// (large ones, see multigrid_solve.h), and the coordinate function along an
// axis.
#pragma once

#include "convert/multigrid_solve.h"
#include "mesh/build_mesh.h"
#include "mesh/progress.h"
#include "mesh/triangle_mesh.h"

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <cstdint>
#include <stdexcept>
#include <vector>

namespace pam {

// TriangleMesh (the conversion's input): see mesh/triangle_mesh.h.

// Thrown for unusable fields or constraints (PAM_ERR_INVALID_ARGUMENT).
struct FieldError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

struct FieldConstraints {
  std::vector<std::pair<std::uint32_t, double>> vertices;  // (vertex, value)
  // Loop constraints: every vertex of a set takes the set's value (§4: an
  // edge loop held at one non-extremal value guides a shoulder, Figure 8).
  std::vector<std::pair<std::vector<std::uint32_t>, double>> loops;
};

// The mean-value Laplacian (rows sum to zero, off-diagonal weights
// positive): L(i,j) = w_ij = (tan(a/2) + tan(b/2)) / |x_j - x_i| with a, b
// the angles at x_i beside edge ij. O(m). Throws FieldError for a
// degenerate triangle (zero-length edge).
// Polls `ticker` (if any) as it goes.
Eigen::SparseMatrix<double> mean_value_laplacian(const TriangleMesh& mesh, ProgressTicker* ticker = nullptr);

// Which solver produced a harmonic field.
enum class HarmonicSolver { SparseLU, Multigrid };

struct HarmonicFieldOptions {
  // Reduced systems with at least this many free vertices go to multigrid,
  // smaller ones to SparseLU. Measured on the shared scans (best of 7,
  // coarse level 1000): multigrid takes 9.5 / 19 / 18 / 43 ms where SparseLU
  // takes 15 / 26 / 28 / 126 ms at 3.5k / 6.9k / 5.3k / 14.6k unknowns
  // (bunny, man, head, armadillo), and 3.3x less at 1.2e5, 5x at 5.5e5
  // (SparseLU's fill grows faster than linearly). Below 2000 unknowns
  // SparseLU takes a few milliseconds and is exact.
  Eigen::Index multigrid_min_unknowns = 2000;
  // The multigrid's settings. Its tolerance is taken relative to the largest
  // |constraint value|, because the rounding floor of the residual scales
  // with the field: 1e-15 is at or below what SparseLU reaches on every
  // system of 2e4 unknowns or more we measured (1.5e-15 to 2.4e-14 for
  // fields in [0, 1]) and 2-4x above the floor.
  MultigridOptions multigrid = {.tolerance = 1e-15};
  // Polled through the assembly and the solve (may be null); a cancel throws
  // CancelledError.
  ProgressTicker* ticker = nullptr;
};

struct HarmonicFieldReport {
  HarmonicSolver solver = HarmonicSolver::SparseLU;  // the solver whose result was returned
  bool multigrid_failed = false;  // multigrid ran, did not converge; SparseLU took over
  Eigen::Index unknowns = 0;      // free vertices (the size of the reduced system)
  MultigridReport multigrid;      // when multigrid ran
};

// Solve L f = 0 on free vertices with f fixed on constrained ones (each
// connected component needs a constraint with two distinct values overall).
// Solver: SparseLU below options.multigrid_min_unknowns free vertices;
// above, multigrid_solve, with SparseLU as the fallback if it does not
// reach its tolerance (report->multigrid_failed). `report` (optional)
// receives which solver ran. Cost: one sparse LU factorisation, or O(m)
// per multigrid iteration (7-20 iterations measured). Deterministic. Throws
// FieldError naming the problem (bad vertex id, conflicting values for one
// vertex, non-finite value, no or constant constraints, a component without
// constraints).
Eigen::VectorXd harmonic_field(const TriangleMesh& mesh, const FieldConstraints& constraints,
                               const HarmonicFieldOptions& options,
                               HarmonicFieldReport* report = nullptr);

// The same with the default options.
Eigen::VectorXd harmonic_field(const TriangleMesh& mesh, const FieldConstraints& constraints);

// f(v) = <x_v, axis>. Throws FieldError for a zero or non-finite axis.
Eigen::VectorXd coordinate_field(const TriangleMesh& mesh, const Eigen::Vector3d& axis);

// max over free vertices of |(L f)_i| / sum_j w_ij: the relative harmonic
// residual (0 for an exact solution).
double harmonic_residual(const Eigen::SparseMatrix<double>& laplacian, const Eigen::VectorXd& f,
                         const std::vector<bool>& constrained);

// The paper's method, for comparison in bench/ (§6, Table 1): Jacobi
// iterations f_i <- sum_j w_ij f_j / sum_j w_ij from `initial` until the
// relative residual drops below `tolerance` or `max_iterations` pass.
// Returns the iterations used.
int jacobi_harmonic(const Eigen::SparseMatrix<double>& laplacian, const std::vector<bool>& constrained,
                    Eigen::VectorXd& f, double tolerance, int max_iterations);

}  // namespace pam
