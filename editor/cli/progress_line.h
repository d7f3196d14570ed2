// SPDX-License-Identifier: MIT
#pragma once
// The one-line progress bar long commands (render, mesh) draw on stderr: redrawn at most ten
// times a second so it costs nothing measurable. Callers show it only on a terminal.
#include <chrono>
#include <string>

namespace fx::cli {

class ProgressLine {
 public:
  // `done` of `total` units finished after `seconds`; `position` says where, e.g. "tile 3/12".
  void update(long long done, long long total, const std::string& position, double seconds);
  void finish();  // ends the line, if one was drawn

 private:
  std::chrono::steady_clock::time_point last_draw_{};
  bool shown_ = false;
};

// "42.0s", "3m05s", "1h02m".
std::string format_duration(double seconds);

}  // namespace fx::cli
