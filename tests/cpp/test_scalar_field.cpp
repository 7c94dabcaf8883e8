// Scalar fields for conversion (§4): mean-value Laplacian, harmonic fields
// from vertex and loop constraints, coordinate fields, errors.
#include "convert/auto_constraints.h"
#include "convert/multigrid_solve.h"
#include "convert/scalar_field.h"
#include "convert/triangle_topology.h"
#include "examples/implicit_creature.h"
#include "mesh/fixtures.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace pam;

namespace {

// A capsule's polygons with each quad split along a diagonal: a closed
// triangle mesh with poles 0 (south) and n-1 (north).
TriangleMesh triangulated_capsule(std::uint32_t loops, std::uint32_t spines) {
  const PolygonArrays a = capsule_polygons(loops, spines, 1.0, 4.0);
  TriangleMesh t;
  t.positions = Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>>(
      a.positions.data(), Eigen::Index(a.positions.size() / 3), 3);
  std::vector<Eigen::Vector3i> tris;
  std::size_t at = 0;
  for (std::uint32_t n : a.sizes) {
    const auto* f = &a.indices[at];
    tris.emplace_back(int(f[0]), int(f[1]), int(f[2]));
    if (n == 4) tris.emplace_back(int(f[0]), int(f[2]), int(f[3]));
    at += n;
  }
  t.triangles.resize(Eigen::Index(tris.size()), 3);
  for (std::size_t i = 0; i < tris.size(); ++i) t.triangles.row(Eigen::Index(i)) = tris[i];
  return t;
}

}  // namespace

TEST(ConvertScalarField, MeanValueLaplacianRowsSumToZeroWithPositiveWeights) {
  const TriangleMesh t = triangulated_capsule(6, 10);
  const auto L = mean_value_laplacian(t);
  const Eigen::VectorXd ones = Eigen::VectorXd::Ones(t.positions.rows());
  EXPECT_LT((L * ones).cwiseAbs().maxCoeff(), 1e-12);
  for (Eigen::Index c = 0; c < L.outerSize(); ++c)
    for (Eigen::SparseMatrix<double>::InnerIterator it(L, c); it; ++it)
      if (it.row() != it.col()) {
        EXPECT_GT(it.value(), 0.0);
      }
}

TEST(ConvertScalarField, HarmonicFieldBetweenThePoles) {
  const std::uint32_t loops = 8, spines = 12;
  const TriangleMesh t = triangulated_capsule(loops, spines);
  const std::uint32_t south = 0, north = std::uint32_t(t.positions.rows() - 1);
  FieldConstraints c;
  c.vertices = {{south, 0.0}, {north, 1.0}};
  const Eigen::VectorXd f = harmonic_field(t, c);
  EXPECT_EQ(f[south], 0.0);
  EXPECT_EQ(f[north], 1.0);
  // Maximum principle, and the loops' mean values increase from south to north.
  EXPECT_GE(f.minCoeff(), 0.0);
  EXPECT_LE(f.maxCoeff(), 1.0);
  double previous = 0;
  for (std::uint32_t i = 0; i < loops; ++i) {
    const double mean = f.segment(1 + i * spines, spines).mean();
    EXPECT_GT(mean, previous);
    previous = mean;
  }
  std::vector<bool> fixed(std::size_t(t.positions.rows()), false);
  fixed[south] = fixed[north] = true;
  EXPECT_LT(harmonic_residual(mean_value_laplacian(t), f, fixed), 1e-10);
}

TEST(ConvertScalarField, LoopConstraintsHoldEveryVertexOfTheLoop) {
  const std::uint32_t loops = 8, spines = 12;
  const TriangleMesh t = triangulated_capsule(loops, spines);
  FieldConstraints c;
  c.vertices = {{0, 0.0}, {std::uint32_t(t.positions.rows() - 1), 1.0}};
  std::vector<std::uint32_t> loop3;
  for (std::uint32_t j = 0; j < spines; ++j) loop3.push_back(1 + 3 * spines + j);
  c.loops = {{loop3, 0.8}};
  const Eigen::VectorXd f = harmonic_field(t, c);
  for (std::uint32_t v : loop3) EXPECT_EQ(f[v], 0.8);
  // Between the south pole and loop 3 the field rises to 0.8 faster than before.
  EXPECT_GT(f.segment(1 + 2 * spines, spines).mean(), 0.5);
}

TEST(ConvertScalarField, JacobiBaselineReachesTheSameField) {
  const TriangleMesh t = triangulated_capsule(6, 8);
  FieldConstraints c;
  c.vertices = {{0, -1.0}, {std::uint32_t(t.positions.rows() - 1), 2.0}};
  const Eigen::VectorXd direct = harmonic_field(t, c);
  const auto L = mean_value_laplacian(t);
  std::vector<bool> fixed(std::size_t(t.positions.rows()), false);
  fixed.front() = fixed.back() = true;
  Eigen::VectorXd f = Eigen::VectorXd::Zero(t.positions.rows());
  f[0] = -1.0;
  f[f.size() - 1] = 2.0;
  const int iterations = jacobi_harmonic(L, fixed, f, 1e-12, 200000);
  EXPECT_LT(iterations, 200000);
  EXPECT_GT(iterations, 10);
  EXPECT_LT((f - direct).cwiseAbs().maxCoeff(), 1e-8);
}

TEST(ConvertScalarField, CoordinateField) {
  const TriangleMesh t = triangulated_capsule(4, 6);
  const Eigen::VectorXd z = coordinate_field(t, Eigen::Vector3d(0, 0, 2));
  EXPECT_DOUBLE_EQ(z[0], -2.0);
  EXPECT_DOUBLE_EQ(z[z.size() - 1], 2.0);
  EXPECT_THROW(coordinate_field(t, Eigen::Vector3d::Zero()), FieldError);
  EXPECT_THROW(coordinate_field(t, Eigen::Vector3d(NAN, 0, 1)), FieldError);
}

TEST(ConvertScalarField, BadConstraintsAreNamed) {
  const TriangleMesh t = triangulated_capsule(4, 6);
  const std::uint32_t north = std::uint32_t(t.positions.rows() - 1);
  auto message = [&](const FieldConstraints& c) {
    try {
      harmonic_field(t, c);
    } catch (const FieldError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message({}).find("no constraints"), std::string::npos);
  EXPECT_NE(message({{{0, 1.0}, {north, 1.0}}, {}}).find("same value"), std::string::npos);
  EXPECT_NE(message({{{0, 1.0}, {0, 2.0}}, {}}).find("two values"), std::string::npos);
  EXPECT_NE(message({{{0, 1.0}, {99999, 2.0}}, {}}).find("out of range"), std::string::npos);
  EXPECT_NE(message({{{0, 1.0}, {north, NAN}}, {}}).find("not finite"), std::string::npos);
  EXPECT_NE(message({{{0, 0.0}}, {{{}, 1.0}}}).find("no vertices"), std::string::npos);
  // A second, unconstrained component makes the system singular.
  TriangleMesh two = t;
  const Eigen::Index n = t.positions.rows(), m = t.triangles.rows();
  two.positions.conservativeResize(2 * n, 3);
  two.positions.bottomRows(n) = t.positions.rowwise() + Eigen::RowVector3d(5, 0, 0);
  two.triangles.conservativeResize(2 * m, 3);
  two.triangles.bottomRows(m) = t.triangles.array() + int(n);
  FieldConstraints c;
  c.vertices = {{0, 0.0}, {north, 1.0}};
  EXPECT_THROW(harmonic_field(two, c), FieldError);
  // A degenerate triangle (two coincident corners).
  TriangleMesh bad = t;
  bad.positions.row(1) = bad.positions.row(2);
  EXPECT_THROW(mean_value_laplacian(bad), FieldError);
}

// The multigrid path (taken above HarmonicFieldOptions::multigrid_min_unknowns
// free vertices) against SparseLU on one mesh: the creature at resolution 60
// (about 2.2e4 triangles, 1.1e4 unknowns) with its automatic constraints,
// through SparseLU by a threshold above its size and through multigrid.
TEST(ConvertScalarField, MultigridGivesTheSparseLUField) {
  CreatureOptions co;
  co.resolution = 60;
  const TriangleMesh t = make_creature(co);
  const FieldConstraints c = automatic_constraints(find_protrusions(t, analyse_triangles(t)));
  HarmonicFieldReport direct_report, mg_report;
  HarmonicFieldOptions direct_options;
  direct_options.multigrid_min_unknowns = std::numeric_limits<Eigen::Index>::max();
  const Eigen::VectorXd direct = harmonic_field(t, c, direct_options, &direct_report);
  EXPECT_EQ(direct_report.solver, HarmonicSolver::SparseLU);
  // The default takes multigrid at this size.
  HarmonicFieldReport default_report;
  harmonic_field(t, c, HarmonicFieldOptions{}, &default_report);
  EXPECT_GE(default_report.unknowns, HarmonicFieldOptions{}.multigrid_min_unknowns);
  EXPECT_EQ(default_report.solver, HarmonicSolver::Multigrid);
  HarmonicFieldOptions o;
  o.multigrid_min_unknowns = 0;
  const Eigen::VectorXd mg = harmonic_field(t, c, o, &mg_report);
  ASSERT_EQ(mg_report.solver, HarmonicSolver::Multigrid);
  EXPECT_FALSE(mg_report.multigrid_failed);
  EXPECT_TRUE(mg_report.multigrid.converged);
  EXPECT_GE(mg_report.multigrid.levels, 2);
  EXPECT_GT(mg_report.multigrid.iterations, 0);
  EXPECT_LE(mg_report.multigrid.iterations, 40);
  EXPECT_LE(mg_report.multigrid.residual, 1e-15);
  for (auto [v, x] : c.vertices) EXPECT_EQ(mg[v], x);
  // The fields agree to what the conditioning allows (both residuals are
  // ~1e-15; the difference measured is ~4e-13).
  EXPECT_LT((mg - direct).cwiseAbs().maxCoeff(), 1e-10);
  std::vector<bool> fixed(std::size_t(t.positions.rows()), false);
  for (auto [v, x] : c.vertices) fixed[v] = true;
  const auto L = mean_value_laplacian(t);
  EXPECT_LE(harmonic_residual(L, mg, fixed), 2e-15);
  // Deterministic: a second run gives the same bits.
  const Eigen::VectorXd again = harmonic_field(t, c, o);
  EXPECT_EQ((again - mg).cwiseAbs().maxCoeff(), 0.0);
}

TEST(ConvertScalarField, MultigridFallsBackToSparseLUWhenItDoesNotConverge) {
  const TriangleMesh t = triangulated_capsule(30, 40);
  FieldConstraints c;
  c.vertices = {{0, 0.0}, {std::uint32_t(t.positions.rows() - 1), 1.0}};
  const Eigen::VectorXd direct = harmonic_field(t, c);
  HarmonicFieldOptions o;
  o.multigrid_min_unknowns = 0;
  o.multigrid.coarse_unknowns = 100;  // several levels, not one direct solve
  o.multigrid.max_iterations = 1;     // far too few
  HarmonicFieldReport report;
  const Eigen::VectorXd f = harmonic_field(t, c, o, &report);
  EXPECT_TRUE(report.multigrid_failed);
  EXPECT_FALSE(report.multigrid.converged);
  EXPECT_EQ(report.solver, HarmonicSolver::SparseLU);
  EXPECT_EQ((f - direct).cwiseAbs().maxCoeff(), 0.0);
  // The errors of the direct path stay the same on the multigrid path.
  TriangleMesh two = t;
  const Eigen::Index n = t.positions.rows(), m = t.triangles.rows();
  two.positions.conservativeResize(2 * n, 3);
  two.positions.bottomRows(n) = t.positions.rowwise() + Eigen::RowVector3d(5, 0, 0);
  two.triangles.conservativeResize(2 * m, 3);
  two.triangles.bottomRows(m) = t.triangles.array() + int(n);
  EXPECT_THROW(harmonic_field(two, c, o), FieldError);
}

TEST(ConvertScalarField, MultigridSolveReportsWhatItCannotDo) {
  // A zero on the diagonal: no smoother, no throw, not converged.
  Eigen::SparseMatrix<double> A(2, 2);
  A.insert(0, 1) = 1.0;
  A.insert(1, 0) = 1.0;
  A.makeCompressed();
  Eigen::VectorXd x, b = Eigen::VectorXd::Ones(2);
  const MultigridReport r = multigrid_solve(A, b, x);
  EXPECT_FALSE(r.converged);
  ASSERT_EQ(x.size(), 2);
  // A small M-matrix (a path graph held at both ends) is solved exactly
  // on its single level.
  const int n = 50;
  Eigen::SparseMatrix<double> P(n, n);
  for (int i = 0; i < n; ++i) {
    P.insert(i, i) = 2.0;
    if (i > 0) P.insert(i, i - 1) = -1.0;
    if (i + 1 < n) P.insert(i, i + 1) = -1.0;
  }
  P.makeCompressed();
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(n), y;
  rhs[n - 1] = 1.0;  // u(0) = 0, u(n+1) = 1: u_i = i / (n + 1)
  const MultigridReport q = multigrid_solve(P, rhs, y);
  EXPECT_TRUE(q.converged);
  EXPECT_EQ(q.levels, 1);
  for (int i = 0; i < n; ++i) EXPECT_NEAR(y[i], double(i + 1) / (n + 1), 1e-12);
}
