// libpam/convert — harmonic and coordinate fields (§4).
#include "convert/scalar_field.h"

#include "mesh/union_find.h"

#include <Eigen/Sparse>
#include <Eigen/SparseLU>

#include <cmath>
#include <algorithm>
#include <numeric>
#include <string>

namespace pam {
namespace {

std::string s(long long v) { return std::to_string(v); }

}  // namespace

Eigen::SparseMatrix<double> mean_value_laplacian(const TriangleMesh& mesh, ProgressTicker* ticker) {
  const Eigen::Index n = mesh.positions.rows(), m = mesh.triangles.rows();
  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(std::size_t(12 * m));
  for (Eigen::Index t = 0; t < m; ++t) {
    if (ticker && (t & 1023) == 0) ticker->poll();
    for (int c = 0; c < 3; ++c) {
      const int i = mesh.triangles(t, c), j = mesh.triangles(t, (c + 1) % 3),
                k = mesh.triangles(t, (c + 2) % 3);
      if (i < 0 || j < 0 || k < 0 || i >= n || j >= n || k >= n)
        throw FieldError("triangle " + s(t) + " uses a vertex out of range");
      const Eigen::Vector3d xi = mesh.positions.row(i), eij = mesh.positions.row(j) - xi.transpose(),
                            eik = mesh.positions.row(k) - xi.transpose();
      const double lij = eij.norm(), lik = eik.norm();
      if (!(lij > 0) || !(lik > 0))
        throw FieldError("triangle " + s(t) + " has a zero-length edge at vertex " + s(i));
      // The angle at x_i in this triangle lies beside edges ij and ik; its
      // half-angle tangent contributes to both weights (Floater 2003).
      const double cosa = std::clamp(eij.dot(eik) / (lij * lik), -1.0, 1.0);
      const double half_tan = std::sqrt((1 - cosa) / (1 + cosa));  // tan(a/2)
      triplets.emplace_back(i, j, half_tan / lij);
      triplets.emplace_back(i, k, half_tan / lik);
      triplets.emplace_back(i, i, -half_tan / lij - half_tan / lik);
    }
  }
  Eigen::SparseMatrix<double> L(n, n);
  if (ticker) ticker->poll();
  L.setFromTriplets(triplets.begin(), triplets.end());
  return L;
}

Eigen::VectorXd harmonic_field(const TriangleMesh& mesh, const FieldConstraints& constraints) {
  return harmonic_field(mesh, constraints, HarmonicFieldOptions{});
}

Eigen::VectorXd harmonic_field(const TriangleMesh& mesh, const FieldConstraints& constraints,
                               const HarmonicFieldOptions& options, HarmonicFieldReport* report) {
  HarmonicFieldReport local;
  HarmonicFieldReport& rep = report ? *report : local;
  rep = HarmonicFieldReport{};
  const Eigen::Index n = mesh.positions.rows();
  std::vector<bool> fixed(std::size_t(n), false);
  Eigen::VectorXd value = Eigen::VectorXd::Zero(n);
  auto fix = [&](std::uint32_t v, double x, const char* what) {
    if (v >= std::uint32_t(n)) throw FieldError(std::string(what) + " vertex " + s(v) + " out of range");
    if (!std::isfinite(x)) throw FieldError(std::string(what) + " value for vertex " + s(v) + " is not finite");
    if (fixed[v] && value[v] != x)
      throw FieldError("vertex " + s(v) + " is constrained to two values (" + std::to_string(value[v]) +
                       " and " + std::to_string(x) + ")");
    fixed[v] = true;
    value[v] = x;
  };
  for (auto [v, x] : constraints.vertices) fix(v, x, "constraint");
  for (const auto& [vs, x] : constraints.loops) {
    if (vs.empty()) throw FieldError("a loop constraint has no vertices");
    for (std::uint32_t v : vs) fix(v, x, "loop constraint");
  }
  double lo = INFINITY, hi = -INFINITY;
  for (Eigen::Index v = 0; v < n; ++v)
    if (fixed[std::size_t(v)]) {
      lo = std::min(lo, value[v]);
      hi = std::max(hi, value[v]);
    }
  if (!(lo < hi))
    throw FieldError(lo == INFINITY ? "no constraints: a harmonic field needs at least two values"
                                    : "all constraints have the same value: the field would be constant");
  // Every connected part needs a constraint, or its block of the system is
  // singular (rows of the Laplacian sum to zero).
  {
    UnionFind parts{static_cast<std::size_t>(n)};
    for (Eigen::Index t = 0; t < mesh.triangles.rows(); ++t)
      for (int c = 0; c < 3; ++c) {
        const int a = mesh.triangles(t, c), b = mesh.triangles(t, (c + 1) % 3);
        if (a >= 0 && b >= 0 && a < n && b < n) parts.unite(std::uint32_t(a), std::uint32_t(b));
      }
    std::vector<bool> part_fixed(std::size_t(n), false);
    for (Eigen::Index v = 0; v < n; ++v)
      if (fixed[std::size_t(v)]) part_fixed[parts.find(std::uint32_t(v))] = true;
    for (Eigen::Index v = 0; v < n; ++v)
      if (!part_fixed[parts.find(std::uint32_t(v))])
        throw FieldError("the connected part of the mesh holding vertex " + s(v) +
                         " has no constraint; give each part at least one");
  }
  ProgressTicker none;
  ProgressTicker& progress = options.ticker ? *options.ticker : none;
  progress.poll();
  const Eigen::SparseMatrix<double> L = mean_value_laplacian(mesh, options.ticker);
  progress.poll();
  // Reduced system on the free vertices: L_ff f_f = -L_fc f_c.
  std::vector<Eigen::Index> index(std::size_t(n), -1);
  Eigen::Index nf = 0;
  for (Eigen::Index v = 0; v < n; ++v)
    if (!fixed[std::size_t(v)]) index[std::size_t(v)] = nf++;
  std::vector<Eigen::Triplet<double>> t;
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(nf);
  for (Eigen::Index col = 0; col < L.outerSize(); ++col) {
    if ((col & 1023) == 0) progress.poll();
    for (Eigen::SparseMatrix<double>::InnerIterator it(L, col); it; ++it) {
      const Eigen::Index r = index[std::size_t(it.row())];
      if (r < 0) continue;
      const Eigen::Index c = index[std::size_t(it.col())];
      if (c >= 0) t.emplace_back(r, c, it.value());
      else rhs[r] -= it.value() * value[it.col()];
    }
  }
  Eigen::VectorXd f = value;
  rep.unknowns = nf;
  if (nf > 0) {
    Eigen::SparseMatrix<double> A(nf, nf);
    progress.poll();
    A.setFromTriplets(t.begin(), t.end());
    std::vector<Eigen::Triplet<double>>().swap(t);  // the solvers need the memory more
    progress.poll();
    Eigen::VectorXd x;
    bool solved = false;
    if (nf >= options.multigrid_min_unknowns) {
      // The residual's rounding floor grows with the field's magnitude, so
      // the tolerance is relative to it (the maximum principle bounds the
      // field by the largest |constraint value|).
      MultigridOptions mg = options.multigrid;
      mg.tolerance *= std::max(std::abs(lo), std::abs(hi));
      mg.ticker = options.ticker;
      rep.multigrid = multigrid_solve(A, rhs, x, mg);
      solved = rep.multigrid.converged && x.allFinite();
      rep.solver = solved ? HarmonicSolver::Multigrid : HarmonicSolver::SparseLU;
      rep.multigrid_failed = !solved;
    }
    if (!solved) {
      Eigen::SparseLU<Eigen::SparseMatrix<double>> lu;
      lu.analyzePattern(A);
      progress.poll();
      lu.factorize(A);
      progress.poll();
      if (lu.info() != Eigen::Success)
        throw FieldError(
            "the harmonic system is singular: a connected part of the mesh has no constraint");
      x = lu.solve(rhs);
      if (lu.info() != Eigen::Success || !x.allFinite())
        throw FieldError(
            "the harmonic system could not be solved: a connected part of the mesh has no "
            "constraint");
    }
    for (Eigen::Index v = 0; v < n; ++v)
      if (index[std::size_t(v)] >= 0) f[v] = x[index[std::size_t(v)]];
  }
  return f;
}

Eigen::VectorXd coordinate_field(const TriangleMesh& mesh, const Eigen::Vector3d& axis) {
  if (!axis.allFinite() || !(axis.norm() > 0)) throw FieldError("the axis must be finite and non-zero");
  return mesh.positions * axis.normalized();
}

double harmonic_residual(const Eigen::SparseMatrix<double>& L, const Eigen::VectorXd& f,
                         const std::vector<bool>& constrained) {
  const Eigen::VectorXd r = L * f;
  double worst = 0;
  for (Eigen::Index i = 0; i < f.size(); ++i) {
    if (constrained[std::size_t(i)]) continue;
    const double diag = -L.coeff(i, i);
    if (diag > 0) worst = std::max(worst, std::abs(r[i]) / diag);
  }
  return worst;
}

int jacobi_harmonic(const Eigen::SparseMatrix<double>& L, const std::vector<bool>& constrained,
                    Eigen::VectorXd& f, double tolerance, int max_iterations) {
  const Eigen::VectorXd diag = -L.diagonal();
  // Off-diagonal part times f, row by row: (L f)_i + diag_i f_i.
  const Eigen::SparseMatrix<double, Eigen::RowMajor> R = L;
  Eigen::VectorXd next = f;
  for (int it = 1; it <= max_iterations; ++it) {
    for (Eigen::Index i = 0; i < R.outerSize(); ++i) {
      if (constrained[std::size_t(i)]) continue;
      double sum = 0;
      for (Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator e(R, i); e; ++e)
        if (e.col() != i) sum += e.value() * f[e.col()];
      next[i] = sum / diag[i];
    }
    f.swap(next);
    if (harmonic_residual(L, f, constrained) < tolerance) return it;
  }
  return max_iterations;
}

}  // namespace pam
