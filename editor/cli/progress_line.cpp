// SPDX-License-Identifier: MIT
#include "progress_line.h"

#include <cstdio>

namespace fx::cli {

std::string format_duration(double seconds) {
  char text[32];
  if (seconds >= 3600)
    std::snprintf(text, sizeof text, "%dh%02dm", static_cast<int>(seconds / 3600), static_cast<int>(seconds / 60) % 60);
  else if (seconds >= 60)
    std::snprintf(text, sizeof text, "%dm%02ds", static_cast<int>(seconds / 60), static_cast<int>(seconds) % 60);
  else std::snprintf(text, sizeof text, "%.1fs", seconds);
  return text;
}

void ProgressLine::update(long long done, long long total, const std::string& position, double seconds) {
  const auto now = std::chrono::steady_clock::now();
  const bool last = done >= total;
  if (!last && shown_ && now - last_draw_ < std::chrono::milliseconds(100)) return;
  last_draw_ = now;
  shown_ = true;
  const double fraction = total > 0 ? static_cast<double>(done) / static_cast<double>(total) : 1.0;
  constexpr int kWidth = 30;
  const int filled = static_cast<int>(fraction * kWidth);
  const double eta = fraction > 0 ? seconds * (1.0 - fraction) / fraction : 0.0;
  std::fprintf(stderr, "\r[%s%s] %3d%%  %s  %s elapsed, %s left  ",
               std::string(static_cast<size_t>(filled), '#').c_str(),
               std::string(static_cast<size_t>(kWidth - filled), '.').c_str(), static_cast<int>(fraction * 100.0),
               position.c_str(), format_duration(seconds).c_str(), format_duration(eta).c_str());
  std::fflush(stderr);
}

void ProgressLine::finish() {
  if (shown_) std::fputs("\n", stderr);
  shown_ = false;
}

}  // namespace fx::cli
