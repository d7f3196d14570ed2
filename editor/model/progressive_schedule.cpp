#include "model/progressive_schedule.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace fx::editor {

double still_frame_budget(double last_frame_seconds, double last_render_seconds) {
  const double rest_of_frame = std::max(0.0, last_frame_seconds - last_render_seconds);
  return std::clamp(kTargetFrameSeconds - rest_of_frame, kMinFrameBudget, kMaxFrameBudget);
}

double adapted_moving_scale(double scale, double pass_seconds, double last_frame_seconds, double previous_pass_seconds) {
  const double rest_of_frame = std::max(0.0, last_frame_seconds - previous_pass_seconds);
  const double budget = std::clamp(0.040 - rest_of_frame, 0.008, 0.040), cost = std::max(1e-4, pass_seconds);
  const double fitted = std::clamp(scale * std::sqrt(budget / cost), 1.0 / 16.0, 0.5);
  return std::round(fitted * 64.0) / 64.0;
}

void ProgressiveStats::record_still(double work_seconds, double budget_seconds) {
  ++still_frames;
  max_still_work = std::max(max_still_work, work_seconds);
  max_budget = std::max(max_budget, budget_seconds);
}

std::string ProgressiveStats::report(double slowest_draw_seconds) const {
  char line[320];
  std::snprintf(line, sizeof line,
                "progressive: %lld still frames with render work, max work %.2f ms, max budget %.2f ms, slowest draw "
                "%.2f ms; full-resolution samples %d, the first in %lld frames; %lld paused frames",
                still_frames, max_still_work * 1e3, max_budget * 1e3, slowest_draw_seconds * 1e3, full_samples,
                frames_to_first_full_sample, paused_frames);
  return line;
}

}  // namespace fx::editor
