// cli/progress.cpp — the conversion's progress bar and progress lines.
#include "progress.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <unistd.h>

namespace pamesh::cli {

namespace {

constexpr int kStageCount = PAM_CONVERT_REPORT + 1;

const char* stage_name(int stage) {
  switch (stage) {
    case PAM_CONVERT_FIELD: return "field";
    case PAM_CONVERT_EMBED: return "embed";
    case PAM_CONVERT_FRONT: return "front";
    case PAM_CONVERT_DUAL: return "dual";
    case PAM_CONVERT_VALIDATE: return "validate";
    case PAM_CONVERT_REPORT: return "report";
    default: return "?";
  }
}

}  // namespace

ConvertProgress::ConvertProgress(ProgressMode mode) : mode_(mode) {
  if (mode_ == ProgressMode::Auto)
    mode_ = ::isatty(STDERR_FILENO) ? ProgressMode::Bar : ProgressMode::Lines;
}

void ConvertProgress::attach(pam_convert_options& options) {
  if (mode_ == ProgressMode::None) return;
  options.progress = &ConvertProgress::callback;
  options.progress_user = this;
}

int ConvertProgress::callback(pam_convert_stage stage, double fraction, void* user) {
  static_cast<ConvertProgress*>(user)->update(stage, fraction);
  return 0;  // never cancels
}

// The conversion goes back to the embedding when it refits (adding levels
// where the PAM strays from the input), so both forms count those passes
// instead of seeming to lose progress.
void ConvertProgress::update(pam_convert_stage stage, double fraction) {
  const int s = int(stage);
  const int percent = int(std::lround(std::clamp(fraction, 0.0, 1.0) * 100));
  if (s == stage_ && percent == percent_) return;  // redraw only what changed
  if (s != stage_) {
    // The library moves on only once a stage is done, whatever fraction it
    // last reported (some stages report coarsely).
    if (mode_ == ProgressMode::Lines && stage_ >= 0) print_stage_line(/*done=*/true);
    if (s < stage_) ++refit_;
    stage_ = s;
    stage_start_ = std::chrono::steady_clock::now();
  }
  percent_ = percent;
  if (mode_ == ProgressMode::Bar) draw_bar();
}

void ConvertProgress::draw_bar() {
  constexpr int kWidth = 30;
  char bar[kWidth + 1];
  const int filled = percent_ * kWidth / 100;
  for (int i = 0; i < kWidth; ++i) bar[i] = i < filled ? '#' : '-';
  bar[kWidth] = '\0';
  char refit[24] = "";
  if (refit_ > 0) std::snprintf(refit, sizeof refit, "  refit %d", refit_);
  // Fixed-width fields so a shorter frame fully covers the previous one.
  std::fprintf(stderr, "\rconverting %d/%d %-8s [%s] %3d%%%-12s", stage_ + 1, kStageCount,
               stage_name(stage_), bar, percent_, refit);
  std::fflush(stderr);
  drawn_ = true;
}

// One line per stage, when it ends: how far it got and how long it took.
void ConvertProgress::print_stage_line(bool done) {
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - stage_start_).count();
  char refit[24] = "";
  if (refit_ > 0) std::snprintf(refit, sizeof refit, "  (refit %d)", refit_);
  std::fprintf(stderr, "converting %d/%d %-8s %3d%%  %.3f s%s%s\n", stage_ + 1, kStageCount,
               stage_name(stage_), done ? 100 : percent_, seconds, refit, done ? "" : "  stopped");
  std::fflush(stderr);
}

void ConvertProgress::finish(bool completed) {
  if (mode_ == ProgressMode::Lines && stage_ >= 0) print_stage_line(completed);
  if (mode_ == ProgressMode::Bar && drawn_) {
    std::fputc('\n', stderr);
    std::fflush(stderr);
  }
  stage_ = -1;
  drawn_ = false;
}

}  // namespace pamesh::cli
