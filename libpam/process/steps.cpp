// libpam/process — the whole-mesh methods of §5 as journaled steps (steps.h).
#include "process/steps.h"

#include "mesh/progress.h"
#include "process/polar_subdivision.h"

#include <cmath>

#include <numeric>
#include <stdexcept>
#include <string>
#include <vector>

namespace pam {

namespace {

// Puts `result` in place of `pam`, as one snapshot step when journaled.
void put(Mesh& pam, Journal* journal, Mesh result, const char* name) {
  if (journal)
    journal->replace(pam, std::move(result), name);
  else
    pam = std::move(result);
}

}  // namespace

void check_polar_levels(std::uint32_t levels) {
  if (levels < 1 || levels > kMaxPolarLevels)
    throw std::invalid_argument("levels must be between 1 and " + std::to_string(kMaxPolarLevels));
}

void polar_subdivide_step(Mesh& pam, Journal* journal, std::uint32_t levels,
                          const std::function<bool(double)>& progress) {
  check_polar_levels(levels);
  // Each level has about 4 times the faces of the one before: level i takes
  // the share 4^i / sum of the whole.
  ProgressTicker ticker(progress);
  double total = 0, done = 0;
  for (std::uint32_t i = 0; i < levels; ++i) total += std::ldexp(1.0, 2 * int(i));
  ticker.report(0);
  Mesh result;
  for (std::uint32_t i = 0; i < levels; ++i) {
    const double share = std::ldexp(1.0, 2 * int(i)) / total;
    const auto range = ticker.sub_range(done, done + share);
    result = polar_subdivide(i == 0 ? pam : result, &ticker);
    ticker.restore_range(range);
    done += share;
  }
  ticker.report(1);
  put(pam, journal, std::move(result), "polar subdivision");
}

SimplifyResult simplify_step(Mesh& pam, Journal* journal, const SimplifyOptions& options) {
  Mesh work = pam;
  const SimplifyResult r = simplify(work, nullptr, options);
  put(pam, journal, std::move(work), "simplify");
  return r;
}

void check_refit_options(const RefitOptions& o) {
  if (o.iterations > 10000) throw std::invalid_argument("iterations must be at most 10000");
  if (o.fit_rounds > 10000) throw std::invalid_argument("fit_rounds must be at most 10000");
  if (!(o.step > 0 && o.step <= 1)) throw std::invalid_argument("step must be in (0, 1]");
}

void refit_step(Mesh& pam, Journal* journal, const TriangleMesh& source,
                const RefitOptions& options) {
  check_refit_options(options);
  Mesh work = pam;
  refit(work, source, options);
  if (journal) {
    std::vector<std::uint32_t> ids(pam.n_vertices());
    std::iota(ids.begin(), ids.end(), 0u);
    journal->record_move(pam, "refit", std::move(ids));
  }
  for (std::size_t i = 0; i < pam.n_vertices(); ++i)
    pam.set_point(VH(int(i)), work.point(VH(int(i))));
}

}  // namespace pam
