// libpam/convert — Petrov-Galerkin smoothed-aggregation multigrid as a
// BiCGSTAB preconditioner (see multigrid_solve.h).
#include "convert/multigrid_solve.h"

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseLU>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace pam {
namespace {

using ColMatrix = Eigen::SparseMatrix<double>;
using RowMatrix = Eigen::SparseMatrix<double, Eigen::RowMajor>;
using Index = Eigen::Index;

// Aggregates of the strength graph (Vaněk, Mandel, Brezina 1996). Pass 1:
// a vertex whose strong neighbours are all still free founds an aggregate
// of itself and them. Pass 2: a vertex left over joins the pass-1 aggregate
// of its strongest neighbour (pass-1 aggregates only, so aggregates do not
// snake along the mesh). Pass 3: what still remains groups with its free
// strong neighbours. On a triangle mesh that is one vertex ring per
// aggregate, a coarsening by 6-8. Strength uses |A| + |A|^T so that the
// graph is symmetric whatever the asymmetry of A; vertices joined only by
// weak couplings (the tiny-edge clusters of marching-tetrahedra meshes
// against their surroundings) stay apart, which is what lets a constant per
// aggregate represent their slow modes. Visiting vertices in index order
// makes it deterministic. Returns the aggregate of every vertex; `count`
// receives the number of aggregates.
std::vector<Index> aggregate(const RowMatrix& A, double strength, Index& count) {
  const Index n = A.rows();
  const RowMatrix abs_a = A.cwiseAbs();
  const RowMatrix abs_t = abs_a.transpose();
  const RowMatrix S = abs_a + abs_t;
  const Eigen::VectorXd diag = S.diagonal();
  std::vector<Index> begin(std::size_t(n) + 1, 0), target;
  std::vector<double> weight;
  target.reserve(std::size_t(S.nonZeros()));
  weight.reserve(std::size_t(S.nonZeros()));
  for (Index i = 0; i < n; ++i) {
    for (RowMatrix::InnerIterator it(S, i); it; ++it)
      if (it.col() != i && it.value() > 0 &&
          it.value() >= strength * std::sqrt(diag[i] * diag[it.col()])) {
        target.push_back(it.col());
        weight.push_back(it.value());
      }
    begin[std::size_t(i) + 1] = Index(target.size());
  }
  auto first_edge = [&](Index i) { return std::size_t(begin[std::size_t(i)]); };
  auto last_edge = [&](Index i) { return std::size_t(begin[std::size_t(i) + 1]); };
  std::vector<Index> agg(std::size_t(n), -1);
  count = 0;
  for (Index i = 0; i < n; ++i) {
    if (agg[std::size_t(i)] >= 0) continue;
    bool free = true;
    for (std::size_t k = first_edge(i); k < last_edge(i) && free; ++k)
      free = agg[std::size_t(target[k])] < 0;
    if (!free) continue;
    agg[std::size_t(i)] = count;
    for (std::size_t k = first_edge(i); k < last_edge(i); ++k) agg[std::size_t(target[k])] = count;
    ++count;
  }
  const std::vector<Index> first = agg;
  for (Index i = 0; i < n; ++i) {
    if (agg[std::size_t(i)] >= 0) continue;
    double best = -1;
    for (std::size_t k = first_edge(i); k < last_edge(i); ++k)
      if (first[std::size_t(target[k])] >= 0 && weight[k] > best) {
        best = weight[k];
        agg[std::size_t(i)] = first[std::size_t(target[k])];
      }
  }
  for (Index i = 0; i < n; ++i) {
    if (agg[std::size_t(i)] >= 0) continue;
    agg[std::size_t(i)] = count;
    for (std::size_t k = first_edge(i); k < last_edge(i); ++k)
      if (agg[std::size_t(target[k])] < 0) agg[std::size_t(target[k])] = count;
    ++count;
  }
  return agg;
}

// Largest |eigenvalue| of D^-1 A by twenty power iterations from a fixed
// pseudo-random start (the constant vector would sit in the near null
// space). The estimate only sets the damping of the prolongation smoother,
// which tolerates an error of 10-20%.
double spectral_radius(const RowMatrix& A, const Eigen::VectorXd& inv_diag) {
  const Index n = A.rows();
  Eigen::VectorXd v(n), w(n);
  std::uint64_t state = 0x9E3779B97F4A7C15ull;
  for (Index i = 0; i < n; ++i) {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    v[i] = double(state >> 11) / double(1ull << 53) - 0.5;
  }
  double rho = 0;
  for (int it = 0; it < 20; ++it) {
    const double norm = v.norm();
    if (!(norm > 0)) break;
    v /= norm;
    w.noalias() = A * v;
    w.array() *= inv_diag.array();
    rho = w.norm();
    v.swap(w);
  }
  return std::isfinite(rho) ? rho : 0.0;
}

class Hierarchy {
 public:
  // Builds the levels from A down (see the header for the method). ok()
  // tells whether it succeeded: it fails on a zero diagonal entry, a
  // coarsening that stalls above the direct size, or a singular coarsest
  // level.
  Hierarchy(const ColMatrix& A, const MultigridOptions& options)
      : sweeps_(std::max(1, options.smoothing_sweeps)) {
    ColMatrix current = A;
    for (;;) {
      if (options.ticker) options.ticker->poll();
      Level level;
      level.A = current;
      level.inv_diag = current.diagonal().cwiseInverse();
      if (!level.inv_diag.allFinite()) return;
      const Index n = current.rows();
      if (n <= options.coarse_unknowns || int(levels_.size()) + 1 >= options.max_levels) {
        levels_.push_back(std::move(level));
        break;
      }
      // Weak couplings dominate some coarse levels; then halve the
      // threshold rather than accept tiny aggregates, whose smoothed
      // operators would fill in level after level.
      Index count = 0;
      std::vector<Index> agg;
      for (double strength = options.strength;; strength /= 2) {
        agg = aggregate(level.A, strength, count);
        if (options.ticker) options.ticker->poll();
        if (3 * count <= n || strength <= options.strength / 16) break;  // at most five tries
      }
      if (options.ticker) options.ticker->poll();
      if (10 * count >= 9 * n) {                      // no real coarsening: this level is the last
        if (n > 8 * options.coarse_unknowns) return;  // too big to factorise cheaply
        levels_.push_back(std::move(level));
        break;
      }
      ColMatrix tentative(n, count);
      {
        std::vector<Eigen::Triplet<double>> t;
        t.reserve(std::size_t(n));
        for (Index i = 0; i < n; ++i) t.emplace_back(i, agg[std::size_t(i)], 1.0);
        tentative.setFromTriplets(t.begin(), t.end());
      }
      // P = (I - w D^-1 A) P_tent and R = P_tent^T (I - w A D^-1), with
      // w = 4 / (3 rho(D^-1 A)). Smoothing P lowers the energy of the coarse
      // basis functions, as in smoothed aggregation; smoothing R with A^T
      // instead of taking R = P^T is what keeps the coarse operator R A P
      // faithful to a non-symmetric A (measured on the creature meshes:
      // with R = P^T the V-cycle diverges; plain aggregation, P = P_tent and
      // R = P_tent^T, needs 2-6 times the iterations).
      const double rho = spectral_radius(level.A, level.inv_diag);
      const double omega = rho > 0 ? 4.0 / (3.0 * rho) : 0.0;
      if (options.ticker) options.ticker->poll();
      const ColMatrix smoothed = level.inv_diag.asDiagonal() * (current * tentative);
      if (options.ticker) options.ticker->poll();
      ColMatrix P = tentative - omega * smoothed;
      P.prune(0.0);
      if (options.ticker) options.ticker->poll();
      const ColMatrix tentative_t = tentative.transpose();
      const ColMatrix a_dinv = current * level.inv_diag.asDiagonal();
      const ColMatrix smoothed_t = tentative_t * a_dinv;
      if (options.ticker) options.ticker->poll();
      ColMatrix R = tentative_t - omega * smoothed_t;
      R.prune(0.0);
      if (options.ticker) options.ticker->poll();
      const ColMatrix ap = current * P;
      if (options.ticker) options.ticker->poll();
      current = R * ap;
      current.prune(0.0);
      level.P = P;
      level.R = R;
      levels_.push_back(std::move(level));
    }
    if (options.ticker) options.ticker->poll();
    coarse_.compute(current);
    if (options.ticker) options.ticker->poll();
    if (coarse_.info() != Eigen::Success) return;
    for (const Level& l : levels_) {
      l.x.resize(l.A.rows());
      l.b.resize(l.A.rows());
      l.r.resize(l.A.rows());
    }
    ok_ = true;
  }

  bool ok() const { return ok_; }
  int levels() const { return int(levels_.size()); }
  Index coarse_unknowns() const { return levels_.empty() ? 0 : levels_.back().A.rows(); }

  // One V-cycle from a zero guess: x ~ A^-1 b. Uses the levels' work
  // vectors, so one call at a time.
  void apply(const Eigen::VectorXd& b, Eigen::VectorXd& x) const {
    levels_.front().b = b;
    cycle(0);
    x = levels_.front().x;
  }

 private:
  struct Level {
    RowMatrix A;  // row-major: Gauss-Seidel and residuals walk rows
    Eigen::VectorXd inv_diag;
    RowMatrix P, R;  // to and from the next level (empty on the last)
    mutable Eigen::VectorXd x, b, r;
  };

  static void gauss_seidel(const Level& l, bool forward) {
    const Index n = l.A.rows();
    const int* outer = l.A.outerIndexPtr();
    const int* inner = l.A.innerIndexPtr();
    const double* value = l.A.valuePtr();
    const double* b = l.b.data();
    const double* inv_diag = l.inv_diag.data();
    double* x = l.x.data();
    for (Index k = 0; k < n; ++k) {
      const Index i = forward ? k : n - 1 - k;
      double s = b[i];
      for (int e = outer[i]; e < outer[i + 1]; ++e) s -= value[e] * x[inner[e]];
      x[i] += s * inv_diag[i];
    }
  }

  void cycle(std::size_t k) const {
    const Level& l = levels_[k];
    if (k + 1 == levels_.size()) {
      l.x = coarse_.solve(l.b);
      return;
    }
    l.x.setZero();
    for (int s = 0; s < sweeps_; ++s) gauss_seidel(l, true);
    l.r.noalias() = l.A * l.x;
    l.r = l.b - l.r;
    const Level& next = levels_[k + 1];
    next.b.noalias() = l.R * l.r;
    cycle(k + 1);
    l.x.noalias() += l.P * next.x;
    for (int s = 0; s < sweeps_; ++s) gauss_seidel(l, false);
  }

  std::vector<Level> levels_;
  Eigen::SparseLU<ColMatrix> coarse_;
  int sweeps_ = 2;
  bool ok_ = false;
};

// The preconditioner in the form Eigen's iterative solvers take. BiCGSTAB
// runs on the row-scaled system D^-1 A x = D^-1 b (D = diag A), whose
// residual is the one the tolerance names; its inverse is A^-1 D, so a
// V-cycle on A applied to D y. The hierarchy stays on the unscaled A: row
// scaling by a diagonal varying 10^3-fold over the mesh spoils the
// aggregation coarse operators.
class VCycle {
 public:
  const Hierarchy* hierarchy = nullptr;
  const Eigen::VectorXd* diag = nullptr;
  ProgressTicker* ticker = nullptr;  // polled at every application
  mutable int applications = 0;

  template <typename M>
  VCycle& analyzePattern(const M&) {
    return *this;
  }
  template <typename M>
  VCycle& factorize(const M&) {
    return *this;
  }
  template <typename M>
  VCycle& compute(const M&) {
    return *this;
  }
  Eigen::VectorXd solve(const Eigen::VectorXd& y) const {
    ++applications;
    if (ticker) ticker->poll();
    Eigen::VectorXd x;
    hierarchy->apply(diag->cwiseProduct(y), x);
    return x;
  }
  Eigen::ComputationInfo info() const { return Eigen::Success; }
};

}  // namespace

MultigridReport multigrid_solve(const ColMatrix& A, const Eigen::VectorXd& b, Eigen::VectorXd& x,
                                const MultigridOptions& options) {
  MultigridReport report;
  const Index n = A.rows();
  if (A.cols() != n || b.size() != n) {
    report.residual = INFINITY;
    return report;
  }
  if (x.size() != n) x = Eigen::VectorXd::Zero(n);
  const Eigen::VectorXd diag = A.diagonal();
  const Eigen::VectorXd inv_diag = diag.cwiseInverse();
  if (!inv_diag.allFinite()) {
    report.residual = INFINITY;
    return report;
  }
  const RowMatrix As = inv_diag.asDiagonal() * A;
  const Eigen::VectorXd bs = inv_diag.cwiseProduct(b);
  auto residual = [&](const Eigen::VectorXd& y) {
    const Eigen::VectorXd r = As * y - bs;
    return r.allFinite() && n > 0 ? r.cwiseAbs().maxCoeff() : (n > 0 ? INFINITY : 0.0);
  };
  report.residual = residual(x);
  if (report.residual <= options.tolerance) {
    report.converged = true;
    return report;
  }
  if (options.ticker) options.ticker->poll();
  const Hierarchy hierarchy(A, options);
  report.levels = hierarchy.levels();
  report.coarse_unknowns = hierarchy.coarse_unknowns();
  if (!hierarchy.ok()) return report;
  Eigen::BiCGSTAB<RowMatrix, VCycle> solver;
  solver.preconditioner().hierarchy = &hierarchy;
  solver.preconditioner().diag = &diag;
  solver.preconditioner().ticker = options.ticker;
  solver.compute(As);
  // BiCGSTAB stops on |r|_2 <= tol |b|_2 with its recursively updated r,
  // which drifts from the true residual near the rounding floor; the goal
  // is on the largest entry of the true one. So run it in rounds: first aim
  // the 2-norm at tolerance * sqrt(n) (the residual spread evenly), then
  // check the true residual and go on from the iterate with the 2-norm aim
  // scaled by how far the largest entry still is from the goal, until the
  // goal, stagnation or the budget (counted in V-cycles, as Eigen's
  // iteration count restarts after a breakdown).
  const double bnorm = bs.norm();
  double aim = options.tolerance * std::sqrt(double(n)) / bnorm;
  const int budget = 2 * std::max(0, options.max_iterations);
  while (solver.preconditioner().applications < budget) {
    const int before = solver.preconditioner().applications;
    solver.setMaxIterations(std::max(1, (budget - before) / 2));
    solver.setTolerance(aim);
    const Eigen::VectorXd next = solver.solveWithGuess(bs, x);
    const int used = solver.preconditioner().applications - before;
    report.iterations += int(solver.iterations());
    const Eigen::VectorXd r = As * next - bs;
    const double worst = r.allFinite() ? r.cwiseAbs().maxCoeff() : INFINITY;
    // Stagnation (at the rounding floor, or a breakdown): keep the best
    // iterate and give up.
    if (!(worst < 0.9 * report.residual) || used == 0) {
      if (worst < report.residual) {
        x = next;
        report.residual = worst;
      }
      break;
    }
    x = next;
    report.residual = worst;
    if (worst <= options.tolerance) {
      report.converged = true;
      break;
    }
    aim = std::min(aim, r.norm() / bnorm) * std::max(0.01, 0.5 * options.tolerance / worst);
  }
  report.vcycles = solver.preconditioner().applications;
  return report;
}

}  // namespace pam
