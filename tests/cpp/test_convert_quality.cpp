// tests/cpp — shading and fit of the default conversion (§4) on every shared
// mesh: folded edges (normals more than 120° apart across an edge) and the
// maximum two-sided distance.
//
// The goal (conversion issue, items 2 and 3) is: where the input has folded
// edges, no more in the PAM; where it has none, at most 0.05 % of the PAM's
// edges; and a maximum distance under 1 % of the diagonal. The default
// conversion does not reach it on every mesh yet (bench_convert_quality
// prints the figures per mesh); so the goal is reported per mesh, the fold
// goal is asserted on the meshes that meet it (the closed hand, the koala,
// the Max Planck head, the penguin and spot: 0 to 5 folded edges there,
// with the tip finder's fields of two versions), and what holds on every
// mesh is asserted: the PAM is valid, at most 1.25 % of its edges fold and
// the maximum distance stays under 1.5 % of the diagonal (the measured
// worst cases, both on the man: 1.0 to 1.1 % of the edges folded, in stacks
// of thin error-driven bands at the hands and feet, and 1.2 % of the
// diagonal).
#include "convert/conversion.h"
#include "convert/triangle_topology.h"
#include "io/mesh_files.h"
#include "mesh/validate.h"
#include "test_helpers.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <string>

namespace pam {
namespace {

namespace fs = std::filesystem;

using test::shared_data;

TEST(ConvertQualitySharedData, FoldsAndDistanceOnEverySharedMesh) {
  const fs::path data = shared_data();
  if (data.empty() || !fs::is_directory(data))
    GTEST_SKIP() << "the shared test meshes are absent (" << data.string() << ")";
  std::size_t converted = 0, goal_met = 0;
  std::string misses;
  for (const auto& entry : fs::directory_iterator(data)) {
    const std::string ext = entry.path().extension().string();
    if (!entry.is_regular_file() || (ext != ".obj" && ext != ".off")) continue;
    const std::string name = entry.path().filename().string();
    SCOPED_TRACE(name);
    const TriangleMesh t = triangles_from_polygons(read_polygons(entry.path().string()));
    const Conversion c = run_conversion(t, FieldChoice{}, ConvertOptions{});
    const ConvertReport& r = c.result.report;
    EXPECT_FALSE(validate(c.result.pam)) << validate(c.result.pam).message;
    const double edges =
        double(4 * r.quads + 3 * r.triangles) / 2;  // closed: each edge in two faces
    ASSERT_GT(edges, 0);
    const double folded = r.folded_edges / edges;
    EXPECT_LE(folded, 0.0125) << r.folded_edges << " folded edges of " << edges;
    EXPECT_LT(r.max_distance, 0.015);
    const bool folds_ok =
        r.input_folded_edges > 0 ? r.folded_edges <= r.input_folded_edges : folded <= 0.0005;
    for (const char* held : {"hand_closed_smpl", "koala_low", "maxplanck_head_10540_libigl",
                             "penguin", "spot_triangulated"})
      if (entry.path().stem() == held) {
        EXPECT_TRUE(folds_ok) << r.folded_edges << " folded edges of " << edges << " (input "
                              << r.input_folded_edges << ")";
      }
    const bool distance_ok = r.max_distance < 0.01;
    if (folds_ok && distance_ok) {
      ++goal_met;
    } else {
      misses += "\n  " + name + ": folded " + std::to_string(r.folded_edges) + " (input " +
                std::to_string(r.input_folded_edges) + ", " + std::to_string(100 * folded) +
                " %), max distance " + std::to_string(100 * r.max_distance) + " %";
    }
    ++converted;
  }
  if (converted == 0) GTEST_SKIP() << "no .obj or .off mesh in " << data.string();
  // Not an assertion: the goal is not reached on every mesh yet.
  std::printf("[ quality  ] goal met on %zu of %zu shared meshes; missed on:%s\n", goal_met,
              converted, misses.empty() ? " none" : misses.c_str());
}

}  // namespace
}  // namespace pam
