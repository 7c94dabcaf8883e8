// cli/progress.h — progress of a conversion (§4) on stderr.
//
// A bar redrawn in place with '\r' belongs on a terminal only: in a log or
// a pipe every frame would pile up on one line. So the default (`auto`)
// draws the bar when stderr is a terminal and otherwise writes one plain
// line per stage; `--progress=bar|lines|none` chooses explicitly.
#pragma once

#include <pam.h>

#include <chrono>

namespace pamesh::cli {

enum class ProgressMode { Auto, Bar, Lines, None };

class ConvertProgress {
 public:
  // Auto becomes Bar when stderr is a terminal (isatty), Lines otherwise.
  explicit ConvertProgress(ProgressMode mode);

  // Points options->progress at this object (nothing for None). The object
  // must outlive the conversion call.
  void attach(pam_convert_options& options);

  // Ends the output after the conversion returned: the bar's line is
  // closed, the last stage's line printed (at 100 % when `completed`, else
  // as far as it got, marked "stopped"). Idempotent.
  void finish(bool completed);

 private:
  static int callback(pam_convert_stage stage, double fraction, void* user);
  void update(pam_convert_stage stage, double fraction);
  void draw_bar();
  void print_stage_line(bool done);

  ProgressMode mode_;
  int stage_ = -1;      // the stage shown (-1 before the first callback)
  int percent_ = -1;    // its last percentage
  int refit_ = 0;       // passes back to an earlier stage (refits add levels)
  bool drawn_ = false;  // the bar is on screen and its line is open
  std::chrono::steady_clock::time_point stage_start_{};
};

}  // namespace pamesh::cli
