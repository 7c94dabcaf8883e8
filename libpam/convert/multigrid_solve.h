// libpam/convert — an algebraic multigrid solver for the large sparse
// systems of the conversion (§4): the reduced mean-value Laplacian
// L_ff f_f = -L_fc f_c. That matrix is an M-matrix up to sign (a diagonal
// of one sign, off-diagonal entries of the other, rows summing to zero
// except beside constraints) but strongly non-symmetric on meshes with
// slivers (w_ij / w_ji reaches 10^3-10^4 on marching-tetrahedra output), and
// its symmetric part is indefinite, so energy-based methods (conjugate
// gradients, smoothed aggregation with R = P^T) do not apply. What works,
// and is used here, is Petrov-Galerkin smoothed aggregation in the spirit
// of Sala and Tuminaro (SIAM J. Sci. Comput. 31, 2008), with one damping
// factor per level instead of one per aggregate: piecewise-constant
// interpolation on aggregates, smoothed by one damped-Jacobi step with A
// for the prolongation P and with A^T for the restriction R, coarse
// operators R A P down to a few thousand unknowns factorised by Eigen's
// SparseLU, Gauss-Seidel smoothing, one V-cycle as the preconditioner of
// Eigen's BiCGSTAB. Sequential (no threads) and deterministic: the same
// system gives bit-identical results on every run.
#pragma once

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "mesh/progress.h"

namespace pam {

struct MultigridOptions {
  // Stop once max_i |(A x - b)_i| / |a_ii| (for the Laplacian: the relative
  // harmonic residual of harmonic_residual in scalar_field.h) is at most this.
  double tolerance = 1e-15;
  // Budget in BiCGSTAB iterations (two V-cycles each) over all restarts.
  int max_iterations = 150;
  // Coarsening stops at a level of at most this many unknowns, which SparseLU
  // factorises.
  // 1000 rather than 2000: the coarse operators fill in, and factorising
  // a 2000-unknown one was a third of the solve on a 1.5e4-unknown scan.
  Eigen::Index coarse_unknowns = 1000;
  int max_levels = 12;
  // i and j belong together in an aggregate when |a_ij| + |a_ji| >=
  // 2 strength sqrt(|a_ii a_jj|). Halved on a level that would coarsen by
  // less than a factor 3 (aggregates too small make the smoothed operators
  // fill in).
  double strength = 0.08;
  // Gauss-Seidel sweeps before (forward) and after (backward) the coarse
  // correction on every level.
  int smoothing_sweeps = 2;
  // Polled during the setup and at every V-cycle (may be null); a cancel
  // throws CancelledError out of multigrid_solve.
  ProgressTicker* ticker = nullptr;
};

struct MultigridReport {
  bool converged = false;            // the residual reached options.tolerance
  int iterations = 0;                // BiCGSTAB iterations over all restarts
  int vcycles = 0;                   // preconditioner applications (the work done)
  int levels = 0;                    // levels of the hierarchy, the finest included
  Eigen::Index coarse_unknowns = 0;  // size of the level solved directly
  double residual = 0;               // max_i |(A x - b)_i| / |a_ii| at the end
};

// Solves A x = b iteratively, starting from x (from zero if x has the wrong
// size). Preconditions: A square; for fast convergence, close to an M-matrix
// up to sign (needed for speed, not for correctness). Effects: x holds the
// best iterate found, converged or not, and the report says which. Cost:
// setup of four sparse matrix products per level and a SparseLU of the
// coarsest level, memory a few times that of A; then O(nnz(A)) per
// iteration, 7-20 iterations to 1e-15 on the creature meshes from 5e3 to
// 5e5 unknowns and on the shared test meshes. Never throws for a singular
// or badly conditioned system (a zero diagonal, a failed coarse
// factorisation, a breakdown, stagnation, the budget exhausted): it returns
// converged = false, and callers fall back to a direct solve. Throws
// std::bad_alloc when memory runs out, and CancelledError when
// options.ticker's callback cancels.
MultigridReport multigrid_solve(const Eigen::SparseMatrix<double>& A, const Eigen::VectorXd& b,
                                Eigen::VectorXd& x, const MultigridOptions& options = {});

}  // namespace pam
