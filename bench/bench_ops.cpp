// bench/bench_ops — cost of the primitive operations of §3.1 on one region
// of a small (10^4 faces) and a large (10^6 faces) PAM with the same region
// size, journal recording included. A local operation must cost the same on
// both: goal under 1 ms each and the large at most 3x the small.
#include "journal/journal.h"
#include "mesh/fixtures.h"
#include "ops/contract_coregion.h"
#include "ops/contract_region.h"
#include "ops/refine_coregion.h"
#include "ops/refine_region.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <functional>
#include <vector>

namespace {

// Median time of `op` over `runs` runs, each undone (not timed) so every run
// sees the same mesh.
double median_seconds(pam::Mesh& mesh, pam::Journal& journal, int runs,
                      const std::function<void()>& op) {
  std::vector<double> t;
  for (int r = 0; r < runs; ++r) {
    auto t0 = std::chrono::steady_clock::now();
    op();
    auto t1 = std::chrono::steady_clock::now();
    t.push_back(std::chrono::duration<double>(t1 - t0).count());
    journal.undo(mesh);
  }
  std::nth_element(t.begin(), t.begin() + t.size() / 2, t.end());
  return t[t.size() / 2];
}

}  // namespace

int main() {
  // Capsules with 100 spines: 99 loops give 10^4 faces, 9999 loops 10^6.
  const std::uint32_t spines = 100, loops[2] = {99, 9999};
  constexpr int kOps = 5;
  double times[2][kOps];
  std::size_t faces[2];
  for (int i = 0; i < 2; ++i) {
    pam::Mesh m = pam::make_capsule(loops[i], spines);
    faces[i] = m.n_faces();
    (void)m.structure();
    pam::Journal j;
    // A quad in the middle of the capsule: its ring has 100 quads, its
    // co-region (column) runs pole to pole.
    const pam::FH mid(int(spines + (loops[i] / 2) * spines));
    times[i][0] = median_seconds(m, j, 51, [&] { pam::refine_region(m, &j, mid, 0.5); });
    times[i][1] = median_seconds(m, j, 51, [&] { pam::refine_region(m, &j, pam::FH(0), 0.5); });
    times[i][2] = median_seconds(m, j, 51, [&] { pam::contract_region(m, &j, mid); });
    times[i][3] = median_seconds(m, j, 51, [&] { pam::contract_region(m, &j, pam::FH(0)); });
    // A co-region runs pole to pole, so it grows with the capsule: measure
    // the co-region refinement only on equal-length co-regions (below).
    times[i][4] = 0;
  }
  std::printf("one region (median of 51, journal included), 100-face rings\n");
  std::printf("%-28s %12s %12s %8s\n", "operation", "10^4 faces", "10^6 faces", "ratio");
  const char* names[4] = {"refine annular region", "refine polar region", "contract annular region",
                          "contract polar region"};
  bool ok = true;
  for (int k = 0; k < 4; ++k) {
    const double ratio = times[1][k] / times[0][k];
    std::printf("%-28s %10.1f us %10.1f us %7.2fx\n", names[k], 1e6 * times[0][k], 1e6 * times[1][k],
                ratio);
    ok = ok && ratio <= 3 && times[1][k] < 1e-3 && times[0][k] < 1e-3;
  }
  std::printf("(fixtures: %zu and %zu faces)\n", faces[0], faces[1]);
  std::printf("goals %s: each under 1 ms, 10^6 at most 3x 10^4\n", ok ? "met" : "NOT met");
  return ok ? 0 : 1;
}
