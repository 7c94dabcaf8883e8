// bench/bench_field — the harmonic field of §4 on the meshes of the paper's
// Table 1 that the shared data folder provides (bunny, armadillo, man,
// head): our sparse direct solve (mean-value Laplacian + SparseLU) against
// the paper's method, Jacobi iterations, run in the same process to the
// same relative residual, beside the paper's field time. Constraints: the
// two vertices extreme along the longest bounding-box axis (values 0 and 1).
// Reads ../shared/data (or $PAMESH_DATA); prints what it skips and why.
//
// The last column names the solver the field took (SparseLU below
// HarmonicFieldOptions::multigrid_min_unknowns free vertices, multigrid with
// its iteration count above).
//
// Goal (conversion issue): the direct solve at least 50x faster than Jacobi.
#include "convert/scalar_field.h"
#include "convert/triangle_topology.h"
#include "io/mesh_files.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

namespace {

using clock_type = std::chrono::steady_clock;
double seconds_since(clock_type::time_point t0) {
  return std::chrono::duration<double>(clock_type::now() - t0).count();
}

}  // namespace

int main() {
  const char* env = std::getenv("PAMESH_DATA");
  const std::filesystem::path data =
      env ? std::filesystem::path(env)
          : std::filesystem::path(PAMESH_SOURCE_DIR) / ".." / "shared" / "data";
  struct Row {
    const char* name;
    const char* file;
    double paper_field_s;  // Table 1, column f
  } rows[] = {{"Bunny", "bunny_6966_libigl.off", 4.23},
              {"Armadillo", "armadillo_29170_odedstein.obj", 13.7},
              {"Man", "human_man_smpl.obj", 8.66},
              {"Head", "maxplanck_head_10540_libigl.obj", 7.17}};
  std::printf("harmonic field, mean-value weights; direct = Laplacian + SparseLU, Jacobi to the same residual\n");
  std::printf("%-10s %8s %10s %12s %12s %9s %11s  %s\n", "model", "tri", "direct s", "Jacobi s",
              "iterations", "speed-up", "paper f s", "solver");
  bool ok = true, any = false;
  for (const Row& r : rows) {
    const std::filesystem::path path = data / r.file;
    if (!std::filesystem::exists(path)) {
      std::printf("%-10s skipped: %s not found\n", r.name, path.string().c_str());
      continue;
    }
    any = true;
    const pam::TriangleMesh t = pam::triangles_from_polygons(pam::read_polygons(path.string()));
    // Constraints at the extremes of the longest axis.
    const Eigen::RowVector3d lo = t.positions.colwise().minCoeff(), hi = t.positions.colwise().maxCoeff();
    Eigen::Index axis;
    (hi - lo).maxCoeff(&axis);
    Eigen::Index vmin, vmax;
    t.positions.col(axis).minCoeff(&vmin);
    t.positions.col(axis).maxCoeff(&vmax);
    pam::FieldConstraints c;
    c.vertices = {{std::uint32_t(vmin), 0.0}, {std::uint32_t(vmax), 1.0}};
    auto t0 = clock_type::now();
    pam::HarmonicFieldReport solver;
    const Eigen::VectorXd f = pam::harmonic_field(t, c, pam::HarmonicFieldOptions{}, &solver);
    const double direct = seconds_since(t0);
    const auto L = pam::mean_value_laplacian(t);
    std::vector<bool> fixed(std::size_t(t.positions.rows()), false);
    fixed[std::size_t(vmin)] = fixed[std::size_t(vmax)] = true;
    const double target = std::max(pam::harmonic_residual(L, f, fixed), 1e-10);
    Eigen::VectorXd g = Eigen::VectorXd::Constant(t.positions.rows(), 0.5);
    g[vmin] = 0.0;
    g[vmax] = 1.0;
    // Jacobi is slow: stop after 60 s and report it as a lower bound.
    t0 = clock_type::now();
    int iterations = 0;
    bool converged = false;
    while (seconds_since(t0) < 60) {
      const int used = pam::jacobi_harmonic(L, fixed, g, target, 2000);
      iterations += used;
      if (used < 2000) {
        converged = true;
        break;
      }
    }
    const double jacobi = seconds_since(t0);
    const double speedup = jacobi / direct;
    const std::string used =
        solver.solver == pam::HarmonicSolver::Multigrid
            ? "multigrid " + std::to_string(solver.multigrid.iterations) + " it"
            : std::string("SparseLU");
    std::printf("%-10s %8lld %10.4f %11.2f%s %12d %8.0fx %11.2f  %s\n", r.name,
                (long long)t.triangles.rows(), direct, jacobi, converged ? " " : "+", iterations,
                speedup, r.paper_field_s, used.c_str());
    if (speedup < 50) ok = false;
  }
  if (!any) {
    std::printf("no meshes found; nothing measured\n");
    return 0;
  }
  std::printf("(+: Jacobi stopped after 60 s before reaching the residual; the speed-up is a lower bound)\n");
  std::printf("goal %s: direct solve at least 50x faster than Jacobi on every row\n", ok ? "met" : "NOT met");
  return ok ? 0 : 1;
}
