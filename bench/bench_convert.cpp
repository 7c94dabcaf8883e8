// bench/bench_convert — triangle mesh → PAM conversion (§4) on the rows of
// the paper's Table 1 we have data for: bunny at 100 slices, armadillo at
// 150, man at 300, head at 150. Prints tri in, slices, faces out, field and
// conversion time beside the paper's figures, and the field by Jacobi
// iterations (the paper's method) run in the same process to the same
// residual. Constraints: automatic (protrusion tips). Then the scaling run:
// a generated creature at 10^4, 10^5 and 10^6 triangles with the fitted
// growth exponent. Every row also names the solver the field took
// (SparseLU, or multigrid with its iterations, levels and residual).
// Goals (conversion issues): field + conversion >= 100x faster than the
// paper on every row, for the paper's pipeline and for the default one
// (with its error-driven refit); direct solve >= 50x faster than Jacobi;
// 10^6 triangles in < 15 s and < 4 GB; moonshot: the armadillo in the
// default mode in < 100 ms.
// Usage: bench_convert [mesh-file [slices]]  (one file: just convert it;
// PAMESH_BENCH_FIT_TOLERANCE and PAMESH_BENCH_FIT_ROUNDS override the
// error-driven slicing's tolerance and rounds, PAMESH_BENCH_NOFIT turns it off)
#include "convert/auto_constraints.h"
#include "convert/convert_mesh.h"
#include "convert/scalar_field.h"
#include "convert/triangle_topology.h"
#include "examples/implicit_creature.h"
#include "io/mesh_files.h"

#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

namespace {

using clock_type = std::chrono::steady_clock;
double seconds_since(clock_type::time_point t0) { return std::chrono::duration<double>(clock_type::now() - t0).count(); }

struct Run {
  pam::ConvertReport report;
  double field_s = 0;
  std::vector<bool> constrained;
  Eigen::VectorXd field;
};

Run convert_auto(const pam::TriangleMesh& mesh, std::uint32_t slices) {
  Run run;
  const auto t0 = clock_type::now();
  const pam::TriangleTopology topo = pam::analyse_triangles(mesh);
  const pam::Protrusions pr = pam::find_protrusions(mesh, topo);
  const pam::FieldConstraints c = pam::automatic_constraints(pr);
  if (std::getenv("PAMESH_BENCH_VERBOSE"))
    for (auto [v, x] : c.vertices)
      std::printf("  constraint %u = %g at (%.3f %.3f %.3f)\n", v, x, mesh.positions(v, 0), mesh.positions(v, 1), mesh.positions(v, 2));
  run.field = pam::harmonic_field(mesh, c);
  run.field_s = seconds_since(t0);
  run.constrained.assign(std::size_t(mesh.positions.rows()), false);
  for (auto [v, x] : c.vertices) run.constrained[v] = true;
  pam::ConvertOptions o;
  o.slices = slices;
  o.report_distance = !std::getenv("PAMESH_BENCH_NOREPORT");
  if (std::getenv("PAMESH_BENCH_NOFIT")) o.fit_tolerance = 0;
  if (const char* r = std::getenv("PAMESH_BENCH_FIT_ROUNDS")) o.fit_rounds = std::uint32_t(std::atoi(r));
  if (const char* r = std::getenv("PAMESH_BENCH_FIT_TOLERANCE")) o.fit_tolerance = std::atof(r);
  const pam::ConvertResult res = pam::convert_to_pam(mesh, run.field, o);
  run.report = res.report;
  if (const char* save = std::getenv("PAMESH_BENCH_SAVE")) pam::save_mesh(res.pam, save);
  return run;
}

// Which solver the harmonic field took, for the tables.
std::string solver_text(const pam::HarmonicFieldReport& r) {
  char text[96];
  if (r.solver == pam::HarmonicSolver::Multigrid)
    std::snprintf(text, sizeof text, "multigrid %d it %d lv res %.1e", r.multigrid.iterations,
                  r.multigrid.levels, r.multigrid.residual);
  else
    std::snprintf(text, sizeof text, "%s",
                  r.multigrid_failed ? "SparseLU (multigrid failed)" : "SparseLU");
  return text;
}

void print_report(const char* name, const pam::ConvertReport& r, double field_s) {
  std::printf("%-12s tri %7u  levels %4u (+%u)  faces %7u  quads %5.1f%%  poles %3u  regions %5u  nodes %5u  "
              "dist max %.4f rms %.5f  folded %u (in %u)  worst SJ %.3f  field %.3f s  convert %.3f s\n",
              name, r.triangles_in, r.levels, r.inserted_levels, r.faces, 100.0 * r.quads / std::max(1u, r.faces), r.poles,
              r.regions, r.skeleton_nodes, r.max_distance, r.rms_distance, r.folded_edges, r.input_folded_edges,
              r.worst_scaled_jacobian, field_s, r.seconds);
}


std::filesystem::path data_folder() {
  const char* env = std::getenv("PAMESH_DATA");
  return env ? std::filesystem::path(env) : std::filesystem::path(PAMESH_SOURCE_DIR) / ".." / "shared" / "data";
}

// The rows of Table 1 we have data for. Field: automatic constraints and the
// harmonic solve; conversion: everything after the field, without the
// quality report (measured afterwards and printed, not timed).
bool table1() {
  struct Row {
    const char* name;
    const char* file;
    std::uint32_t slices;
    std::uint32_t paper_tri, paper_faces;
    double paper_field_s, paper_pam_s;
  } rows[] = {{"Bunny", "bunny_6966_libigl.off", 100, 6966, 11874, 4.23, 2.18},
              {"Armadillo", "armadillo_29170_odedstein.obj", 150, 25944, 21283, 13.7, 13.84},
              {"Man", "human_man_smpl.obj", 300, 20096, 31507, 8.66, 14.97},
              {"Head", "maxplanck_head_10540_libigl.obj", 150, 20016, 37868, 7.17, 9.45}};
  std::printf("Table 1 (paper figures in brackets); automatic constraints; Jacobi = the paper's method, same field and residual\n");
  std::printf("first line: the paper's pipeline (no refit, as Table 1 timed it); 'refit' line: pamesh's default with\n"
              "error-driven refitting (its levels, conversion time, speed-up and distance). Best of 3 runs.\n");
  std::printf("%-10s %14s %7s %16s %9s %9s %10s %9s %9s %8s %8s\n", "model", "tri in", "slices", "faces out", "field s",
              "conv s", "Jacobi s", "vs Jacobi", "vs paper", "max d", "rms d");
  bool ok = true, default_ok = true, any = false;
  double moonshot_s = -1;
  const std::filesystem::path data = data_folder();
  for (const Row& r : rows) {
    const std::filesystem::path path = data / r.file;
    if (!std::filesystem::exists(path)) {
      std::printf("%-10s skipped: %s not found\n", r.name, path.string().c_str());
      continue;
    }
    any = true;
    const pam::TriangleMesh t = pam::triangles_from_polygons(pam::read_polygons(path.string()));
    // Best of three runs for the timed parts (the first also warms caches).
    // paper: the paper's pipeline (slice, front, dual; no refit) — what
    // Table 1 timed; refit: pamesh's default, which adds levels where the
    // PAM strays more than 1.2% of the diagonal from the input.
    double field_s = 1e30, paper_s = 1e30, refit_s = 1e30;
    Eigen::VectorXd f;
    pam::FieldConstraints c;
    pam::ConvertReport rep, rep_refit;
    pam::HarmonicFieldReport solver;
    for (int run = 0; run < 3; ++run) {
      auto t0 = clock_type::now();
      const pam::TriangleTopology topo = pam::analyse_triangles(t);
      c = pam::automatic_constraints(pam::find_protrusions(t, topo));
      f = pam::harmonic_field(t, c, pam::HarmonicFieldOptions{}, &solver);
      field_s = std::min(field_s, seconds_since(t0));
      pam::ConvertOptions o;
      o.slices = r.slices;
      o.report_distance = false;
      o.fit_tolerance = 0;
      t0 = clock_type::now();
      rep = pam::convert_to_pam(t, topo, f, o).report;
      paper_s = std::min(paper_s, seconds_since(t0));
      o.fit_tolerance = pam::ConvertOptions{}.fit_tolerance;
      t0 = clock_type::now();
      rep_refit = pam::convert_to_pam(t, topo, f, o).report;
      refit_s = std::min(refit_s, seconds_since(t0));
    }
    pam::ConvertOptions o;
    o.slices = r.slices;
    o.fit_tolerance = 0;
    const pam::ConvertReport quality = pam::convert_to_pam(t, f, o).report;
    o.fit_tolerance = pam::ConvertOptions{}.fit_tolerance;
    const pam::ConvertReport quality_refit = pam::convert_to_pam(t, f, o).report;
    const double conv_s = paper_s;
    // Jacobi from the mean of the constraint values to the direct solve's residual; stop after 20 s.
    const auto L = pam::mean_value_laplacian(t);
    std::vector<bool> fixed(std::size_t(t.positions.rows()), false);
    Eigen::VectorXd g = Eigen::VectorXd::Constant(t.positions.rows(), 0.5);
    for (auto [v, x] : c.vertices) fixed[v] = true, g[v] = x;
    const double residual = pam::harmonic_residual(L, f, fixed);
    const double target = std::max(residual, 1e-10);
    auto t0 = clock_type::now();
    bool converged = false;
    while (seconds_since(t0) < 20)
      if (pam::jacobi_harmonic(L, fixed, g, target, 2000) < 2000) {
        converged = true;
        break;
      }
    const double jacobi_s = seconds_since(t0);
    const double vs_jacobi = jacobi_s / field_s, vs_paper = (r.paper_field_s + r.paper_pam_s) / (field_s + conv_s);
    std::printf("%-10s %6u [%5u] %7u %7u [%5u] %9.3f %9.3f %9.2f%s %8.0fx %8.0fx %7.2f%% %7.3f%%\n", r.name, rep.triangles_in,
                r.paper_tri, r.slices, rep.faces, r.paper_faces, field_s, conv_s, jacobi_s, converged ? " " : "+",
                vs_jacobi, vs_paper, 100 * quality.max_distance, 100 * quality.rms_distance);
    std::printf("%-10s %46s [%5.2f s] [%5.2f s]\n", "", "paper:", r.paper_field_s, r.paper_pam_s);
    std::printf("%-10s %24s %7u %15s %9.3f %20s %8.0fx %7.2f%% %7.3f%%\n", "  refit", "", rep_refit.levels, "",
                refit_s, "", (r.paper_field_s + r.paper_pam_s) / (field_s + refit_s), 100 * quality_refit.max_distance,
                100 * quality_refit.rms_distance);
    std::printf("%-10s field solver: %s, %lld unknowns, residual %.1e\n", "",
                solver_text(solver).c_str(), (long long)solver.unknowns, residual);
    const double vs_paper_refit = (r.paper_field_s + r.paper_pam_s) / (field_s + refit_s);
    if (vs_jacobi < 50 || vs_paper < 100) ok = false;
    if (vs_paper_refit < 100) default_ok = false;
    if (std::string(r.name) == "Armadillo") moonshot_s = field_s + refit_s;
  }
  if (!any) {
    std::printf("no meshes found in %s; nothing measured\n", data.string().c_str());
    return true;
  }
  std::printf("(+: Jacobi stopped after 20 s before reaching the residual; the ratio is a lower bound)\n");
  std::printf("goal %s: field + conversion >= 100x faster than the paper, direct solve >= 50x faster than Jacobi\n",
              ok ? "met" : "NOT met");
  std::printf("goal %s: the default pipeline (refit line) >= 100x faster than the paper on every row\n",
              default_ok ? "met" : "NOT met");
  if (moonshot_s >= 0)
    std::printf("moonshot %s: the armadillo in the default mode in %.0f ms (goal < 100 ms, field included)\n\n",
                moonshot_s < 0.1 ? "met" : "not met", 1000 * moonshot_s);
  return ok && default_ok;
}

// Growth with input size: the built-in creature at three resolutions.
bool scaling() {
  std::printf("scaling: creature with 4 legs, 100 slices, automatic constraints\n");
  std::printf("%10s %10s %10s %10s %10s %12s  %s\n", "tri in", "field s", "conv s", "total s",
              "faces out", "peak RSS MB", "field solver");
  double lx[3], lt[3], lc[3];
  int k = 0;
  bool ok = true;
  for (std::uint32_t res : {42u, 134u, 423u}) {
    pam::CreatureOptions co;
    co.resolution = res;
    const pam::TriangleMesh t = pam::make_creature(co);
    auto t0 = clock_type::now();
    pam::HarmonicFieldReport solver;
    const Eigen::VectorXd f = pam::harmonic_field(
        t, pam::automatic_constraints(pam::find_protrusions(t, pam::analyse_triangles(t))),
        pam::HarmonicFieldOptions{}, &solver);
    const double field_s = seconds_since(t0);
    pam::ConvertOptions o;
    o.report_distance = false;
    t0 = clock_type::now();
    const pam::ConvertReport rep = pam::convert_to_pam(t, f, o).report;
    const double conv_s = seconds_since(t0);
    struct rusage ru;
    getrusage(RUSAGE_SELF, &ru);
    const double mb = double(ru.ru_maxrss) / 1024;
    std::printf("%10u %10.3f %10.3f %10.3f %10u %12.0f  %s\n", rep.triangles_in, field_s, conv_s,
                field_s + conv_s, rep.faces, mb, solver_text(solver).c_str());
    lx[k] = std::log(double(rep.triangles_in));
    lt[k] = std::log(field_s + conv_s);
    lc[k] = std::log(conv_s);
    ++k;
    if (res == 423u && (field_s + conv_s > 15 || mb > 4096)) ok = false;
  }
  auto slope = [&](const double* y) {
    double mx = 0, my = 0;
    for (int i = 0; i < 3; ++i) mx += lx[i] / 3, my += y[i] / 3;
    double sxy = 0, sxx = 0;
    for (int i = 0; i < 3; ++i) sxy += (lx[i] - mx) * (y[i] - my), sxx += (lx[i] - mx) * (lx[i] - mx);
    return sxy / sxx;
  };
  std::printf("fitted growth exponent: total %.2f, conversion alone %.2f (time ~ triangles^k)\n", slope(lt), slope(lc));
  std::printf("goal %s: 10^6 triangles in < 15 s and < 4 GB\n", ok ? "met" : "NOT met");
  return ok;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc >= 2) {
    pam::TriangleMesh mesh;
    if (std::string(argv[1]).rfind("creature", 0) == 0) {
      pam::CreatureOptions co;
      co.legs = std::uint32_t(std::atoi(argv[1] + 8));
      co.resolution = argc >= 4 ? std::uint32_t(std::atoi(argv[3])) : 64;
      mesh = pam::make_creature(co);
    } else {
      mesh = pam::triangles_from_polygons(pam::read_polygons(argv[1]));
    }
    const std::uint32_t slices = argc >= 3 ? std::uint32_t(std::atoi(argv[2])) : 100;
    try {
      const Run r = convert_auto(mesh, slices);
      print_report(std::filesystem::path(argv[1]).filename().c_str(), r.report, r.field_s);
    } catch (const std::exception& e) {
      std::printf("%s: FAILED: %s\n", argv[1], e.what());
      return 1;
    }
    return 0;
  }
  const bool table_ok = table1();
  const bool scaling_ok = scaling();
  return table_ok && scaling_ok ? 0 : 1;
}
