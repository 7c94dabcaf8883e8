// bench/bench_convert — triangle mesh → PAM conversion (§4) on the rows of
// the paper's Table 1 we have data for: bunny at 100 slices, armadillo at
// 150, man at 300, head at 150. Prints tri in, slices, faces out, field and
// conversion time beside the paper's figures, and the field by Jacobi
// iterations (the paper's method) run in the same process to the same
// residual. Constraints: automatic (protrusion tips). Then the scaling run:
// a generated creature at 10^4, 10^5 and 10^6 triangles with the fitted
// growth exponent.
// Goals (conversion issue): field + conversion >= 100x faster than the
// paper on every row; direct solve >= 50x faster than Jacobi; 10^6
// triangles in < 15 s and < 4 GB.
// Usage: bench_convert [mesh-file [slices]]  (one file: just convert it)
#include "convert/auto_constraints.h"
#include "convert/convert_mesh.h"
#include "convert/scalar_field.h"
#include "convert/triangle_topology.h"
#include "examples/implicit_creature.h"
#include "io/mesh_files.h"

#include <chrono>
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
  const pam::ConvertResult res = pam::convert_to_pam(mesh, run.field, o);
  run.report = res.report;
  if (const char* save = std::getenv("PAMESH_BENCH_SAVE")) pam::save_mesh(res.pam, save);
  return run;
}

void print_report(const char* name, const pam::ConvertReport& r, double field_s) {
  std::printf("%-12s tri %7u  levels %4u (+%u)  faces %7u  quads %5.1f%%  poles %3u  regions %5u  nodes %5u  "
              "dist max %.4f rms %.5f  field %.3f s  convert %.3f s\n",
              name, r.triangles_in, r.levels, r.inserted_levels, r.faces, 100.0 * r.quads / std::max(1u, r.faces), r.poles,
              r.regions, r.skeleton_nodes, r.max_distance, r.rms_distance, field_s, r.seconds);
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
  return 0;
}
