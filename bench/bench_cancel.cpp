// bench/bench_cancel — how soon a long call notices a cancel. On the built-in
// creature at about 10^5 triangles it runs a conversion (automatic field),
// a refit of the result to its source and one level of polar subdivision,
// each with a progress callback that records when it was called, and prints
// the longest gap between calls (from the call's start to its first callback
// and from the last one to its end included). The bar: every gap under
// 100 ms, so a user's cancel is seen within 100 ms anywhere in the call.
// It then cancels each call at ten points of its run and prints the longest
// time from the cancel request to the call's return (the latency a user
// sees), beside the call's uncancelled time (the baseline, same process).
#include "convert/conversion.h"
#include "examples/implicit_creature.h"
#include "mesh/progress.h"
#include "process/refit.h"
#include "process/steps.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>
#include <vector>

namespace {

using clock_type = std::chrono::steady_clock;
double since(clock_type::time_point t0) {
  return std::chrono::duration<double>(clock_type::now() - t0).count();
}

// One long call, given a callback that returns false to cancel.
using Call = std::function<void(const std::function<bool(double)>&)>;

struct Gaps {
  double total = 0, longest = 0;
  std::size_t calls = 0;
};

Gaps measure_gaps(const Call& call) {
  Gaps g;
  const auto t0 = clock_type::now();
  auto last = t0;
  call([&](double) {
    const auto now = clock_type::now();
    g.longest = std::max(g.longest, std::chrono::duration<double>(now - last).count());
    last = now;
    ++g.calls;
    return true;
  });
  const auto end = clock_type::now();
  g.longest = std::max(g.longest, std::chrono::duration<double>(end - last).count());
  g.total = std::chrono::duration<double>(end - t0).count();
  return g;
}

// The longest time from asking to cancel (at ten points of the run) to the
// call's return, and whether every such call did stop with CancelledError.
double measure_cancel(const Call& call, double total, bool& all_cancelled) {
  double worst = 0;
  all_cancelled = true;
  for (int k = 1; k <= 10; ++k) {
    const double at = total * 0.9 * (k - 0.5) / 10.0;  // inside the run, whatever the noise
    const auto t0 = clock_type::now();
    // The user asks at `at`; the callback answers at its next call.
    try {
      call([&](double) { return since(t0) < at; });
      all_cancelled = false;
    } catch (const pam::CancelledError&) {
    } catch (const pam::ConvertError& e) {
      if (e.kind != pam::ConvertErrorKind::Cancelled) throw;
    }
    worst = std::max(worst, since(t0) - at);
  }
  return worst;
}

}  // namespace

int main(int argc, char** argv) {
  pam::CreatureOptions co;
  co.resolution = argc > 1 ? std::uint32_t(std::atoi(argv[1])) : 134;  // about 10^5 triangles
  const pam::TriangleMesh source = pam::make_creature(co);
  std::printf("cancel latency: creature with %lld triangles (bar: every gap < 100 ms)\n",
              static_cast<long long>(source.triangles.rows()));

  pam::FieldChoice field;  // automatic
  pam::ConvertOptions base;
  const pam::Mesh pam_mesh = pam::run_conversion(source, field, base).result.pam;

  const Call convert = [&](const std::function<bool(double)>& cb) {
    pam::ConvertOptions o = base;
    o.progress = [&](pam::ConvertStage, double f) { return cb(f); };
    (void)pam::run_conversion(source, field, o);
  };
  const Call refit = [&](const std::function<bool(double)>& cb) {
    pam::Mesh m = pam_mesh;
    pam::RefitOptions o;
    o.progress = cb;
    pam::refit_step(m, nullptr, source, o);
  };
  const Call subdivide = [&](const std::function<bool(double)>& cb) {
    pam::Mesh m = pam_mesh;
    pam::polar_subdivide_step(m, nullptr, 1, cb);
  };
  struct Row {
    const char* name;
    const Call* call;
  } rows[] = {{"conversion", &convert}, {"refit", &refit}, {"polar subdivision", &subdivide}};
  std::printf("%-18s %10s %10s %12s %16s\n", "call", "time s", "callbacks", "longest gap", "cancel latency");
  bool ok = true;
  for (const Row& r : rows) {
    const Gaps g = measure_gaps(*r.call);
    bool all = false;
    const double latency = measure_cancel(*r.call, g.total, all);
    std::printf("%-18s %10.3f %10zu %9.1f ms %13.1f ms%s\n", r.name, g.total, g.calls, 1e3 * g.longest,
                1e3 * latency, all ? "" : "  (a call finished before its cancel)");
    ok = ok && g.longest < 0.1 && latency < 0.1 && all;
  }
  std::printf("%s\n", ok ? "every call under 100 ms" : "SOME CALL OVER 100 ms");
  return ok ? 0 : 1;
}
