// bench/bench_dynamic_resolution — dynamic resolution after a §6 pose
// (libpam/sculpt/dynamic_resolution.h): a generated 20002-vertex capsule
// (200 rib loops of 100 vertices, radius 1, length 40) has its upper half
// posed with a 3x scale (pin at z = 0, pivot at z = 10), then
// resample_gesture_area runs over the gesture's affected vertices at two
// targets: one above the stretched rib edges (regions only) and one below
// them (co-regions too, each of which runs pole to pole, so it also splits
// ribs outside the area). Printed beside it, measured in the same run, are
// the baselines an app pays anyway or that show the cost is not O(mesh):
// the pose's end (one journal step), one validate() pass over the result,
// the undo + redo of the resampling step, and refine_region alone (with its
// journal step) on a 100-face ring of the unposed lower half, which is what
// each region refinement inside the resampling costs at least.
// Figures are medians over fresh copies of the posed mesh.
// Usage: bench_dynamic_resolution [runs] [rib loops]   (defaults 11, 200)
#include "journal/journal.h"
#include "mesh/fixtures.h"
#include "mesh/validate.h"
#include "ops/refine_region.h"
#include "sculpt/dynamic_resolution.h"
#include "sculpt/pick.h"
#include "sculpt/pose_gesture.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>

namespace {

using namespace pam;
using Vec = OpenMesh::Vec3d;
using clock_type = std::chrono::steady_clock;

double seconds_since(clock_type::time_point t0) {
  return std::chrono::duration<double>(clock_type::now() - t0).count();
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

double longest_edge(const Mesh& m, const std::vector<std::uint32_t>& ids, EdgeKind k) {
  double longest = 0;
  for (std::uint32_t v : ids)
    for (HH h : m.poly().voh_range(VH(int(v))))
      if (m.kind(h) == k) longest = std::max(longest, m.poly().calc_edge_length(h));
  return longest;
}

}  // namespace

int main(int argc, char** argv) {
  const int runs = argc > 1 ? std::max(3, std::atoi(argv[1])) : 11;
  const std::uint32_t loops = argc > 2 ? std::uint32_t(std::max(20, std::atoi(argv[2]))) : 200;
  Mesh mesh = make_capsule(loops, 100, 1.0, 40.0);
  PoseGesture g;
  Journal journal;
  g.begin(mesh, *nearest_vertex(mesh, Vec(1, 0, 0)), *nearest_vertex(mesh, Vec(1, 0, 10)));
  Eigen::Matrix4d M = Eigen::Matrix4d::Identity();
  M.topLeftCorner<3, 3>() *= 3;
  g.update(M);
  const std::vector<std::uint32_t> area(g.affected().begin(), g.affected().end());
  auto t0 = clock_type::now();
  g.end(journal);
  const double end_s = seconds_since(t0);
  const double spine0 = longest_edge(mesh, area, EdgeKind::Spine),
               rib0 = longest_edge(mesh, area, EdgeKind::Rib);
  std::printf(
      "model: generated capsule, %zu vertices; pose (3x scale) moves %zu; longest spine / rib edge "
      "in "
      "the area %.3f / %.3f\n",
      mesh.n_vertices(), area.size(), spine0, rib0);
  std::printf("pose end (one journal step), for reference: %.3f ms\n", 1e3 * end_s);
  {
    // Baseline: refine_region on rings of the lower half (faces stepping
    // through the capsule's rings; each call a fresh ring of 100 faces).
    std::vector<double> t;
    for (int k = 0; k < runs; ++k) {
      Mesh m = mesh;
      Journal j;
      const auto s = clock_type::now();
      int calls = 0;
      for (int f = 200; f < int(m.n_faces()) / 4; f += 300, ++calls)
        refine_region(m, &j, FH(f), 0.5);
      t.push_back(seconds_since(s) / calls);
    }
    std::printf("baseline: refine_region alone (journalled), one 100-face ring: %.3f ms\n\n",
                1e3 * median(t));
  }

  std::printf("%-34s %10s %9s %7s %9s %11s %10s %12s %11s %14s\n", "resample_gesture_area",
              "median", "new verts", "rounds", "regions", "co-regions", "converged", "validate()",
              "undo+redo", "per operation");
  for (const double target : {0.25, 0.15}) {
    ResolutionOptions o;
    o.target_length = target;
    o.min_length = target / 4;
    std::vector<double> t, check, undo_redo;
    ResolutionReport r;
    std::size_t n_after = 0;
    for (int k = 0; k < runs; ++k) {
      Mesh m = mesh;
      Journal j;
      const auto s = clock_type::now();
      r = resample_gesture_area(m, &j, area, o);
      t.push_back(seconds_since(s));
      n_after = m.n_vertices();
      auto v0 = clock_type::now();
      const Violation bad = validate(m);
      check.push_back(seconds_since(v0));
      if (bad) {
        std::printf("INVALID result: %s\n", bad.message.c_str());
        return 1;
      }
      v0 = clock_type::now();
      j.undo(m);
      j.redo(m);
      undo_redo.push_back(seconds_since(v0));
    }
    char label[64];
    std::snprintf(label, sizeof label, "target %.2f (min %.4f)", target, o.min_length);
    const unsigned ops =
        r.refined_regions + r.refined_coregions + r.contracted_regions + r.contracted_coregions;
    std::printf("%-34s %7.2f ms %9u %7u %9u %11u %10s %9.2f ms %8.2f ms %11.3f ms\n", label,
                1e3 * median(t), r.new_vertices, r.rounds, r.refined_regions, r.refined_coregions,
                r.converged ? "yes" : "no", 1e3 * median(check), 1e3 * median(undo_redo),
                ops ? 1e3 * median(t) / ops : 0.0);
    std::printf("%-34s -> %zu vertices\n", "", n_after);
  }
  return 0;
}
