// libpam/mesh — progress and cancellation for long calls (conversion §4,
// refit and subdivision §5). A caller's callback sees a fraction in [0, 1]
// that only grows; returning false cancels, and the call then throws
// CancelledError and changes nothing.
//
// Cancel latency is bounded by how often the callback runs, not by how
// often a stage ends: long loops (field solves, closest-point sweeps, mesh
// building) call poll(), which forwards to the callback whenever
// `interval` has passed since the last call, so a cancel is seen within
// about one interval of work (20 ms by default) however large the input.
#pragma once

#include "mesh/errors.h"

#include <algorithm>
#include <chrono>
#include <functional>
#include <utility>

namespace pam {

// Thrown when a progress callback asks to stop (PAM_ERR_CANCELLED). It is a
// ConvertError of kind Cancelled so that every caller that already maps the
// conversion's cancel maps this one too.
struct CancelledError : ConvertError {
  explicit CancelledError(const std::string& what = "cancelled by the progress callback")
      : ConvertError(ConvertErrorKind::Cancelled, what) {}
};

class ProgressTicker {
 public:
  using Callback = std::function<bool(double)>;  // false: cancel
  using Clock = std::chrono::steady_clock;

  // No callback: every call is a no-op apart from one branch.
  ProgressTicker() = default;
  explicit ProgressTicker(Callback callback,
                          Clock::duration interval = std::chrono::milliseconds(20))
      : callback_(std::move(callback)), interval_(interval), last_(Clock::now()) {}

  bool active() const { return bool(callback_); }

  // Sets the fraction (clamped to [lo, hi] of the current sub-range, never
  // lower than before) and calls the callback now. Throws CancelledError.
  void report(double fraction) {
    if (!callback_) return;
    set(fraction);
    forward();
  }
  // Sets the fraction without calling back (cheap).
  void set(double fraction) {
    fraction_ = std::max(fraction_, lo_ + (hi_ - lo_) * std::clamp(fraction, 0.0, 1.0));
  }
  // Calls the callback with the current fraction if `interval` has passed
  // since it last ran. One clock read (about 20 ns): call it from loops whose
  // body costs a microsecond or more, or every few hundred iterations.
  // Throws CancelledError.
  void poll() {
    if (callback_ && Clock::now() - last_ >= interval_) forward();
  }
  // Map later fractions [0, 1] onto [lo, hi] of the whole (for the stages of
  // one call). Returns the previous sub-range so it can be restored.
  std::pair<double, double> sub_range(double lo, double hi) {
    const auto old = std::make_pair(lo_, hi_);
    lo_ = old.first + (old.second - old.first) * lo;
    hi_ = old.first + (old.second - old.first) * hi;
    set(0);
    return old;
  }
  void restore_range(std::pair<double, double> range) { lo_ = range.first, hi_ = range.second; }

 private:
  void forward() {
    last_ = Clock::now();
    if (!callback_(fraction_)) throw CancelledError();
  }
  Callback callback_;
  Clock::duration interval_{};
  Clock::time_point last_{};
  double fraction_ = 0, lo_ = 0, hi_ = 1;
};

}  // namespace pam
