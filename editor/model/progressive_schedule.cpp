// SPDX-License-Identifier: MIT
#include "model/progressive_schedule.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace fx::editor {

double still_frame_budget(double last_frame_seconds, double last_render_seconds) {
  const double rest_of_frame = std::max(0.0, last_frame_seconds - last_render_seconds);
  // When the rest alone misses the target, a fifth of it keeps the UI near the rate it can reach
  // without starving the accumulation.
  const double floor = std::clamp(0.2 * rest_of_frame, kMinFrameBudget, kMaxFrameBudget);
  return std::clamp(kTargetFrameSeconds - rest_of_frame, floor, kMaxFrameBudget);
}

double adapted_moving_scale(double scale, double pass_seconds, double last_frame_seconds,
                            double previous_pass_seconds) {
  const double rest_of_frame = std::max(0.0, last_frame_seconds - previous_pass_seconds);
  // The same target a still frame aims at: an orbit should feel as fluid as the UI.
  const double budget = std::clamp(kTargetFrameSeconds - rest_of_frame, 0.008, kTargetFrameSeconds);
  const double cost = std::max(1e-4, pass_seconds);
  const double fitted = std::clamp(scale * std::sqrt(budget / cost), 1.0 / 16.0, 0.5);
  return std::round(fitted * 64.0) / 64.0;
}

ProgressiveState::ProgressiveState(int max_samples, double moving_scale)
    : max_samples_(std::max(1, max_samples)), fixed_moving_scale_(moving_scale > 0.0) {
  if (fixed_moving_scale_) moving_scale_ = moving_scale;
}

ProgressiveStep ProgressiveState::plan(const ProgressiveInput& in) {
  ProgressiveStep step;
  if (in.width <= 0 || in.height <= 0) return step;
  budget_ = still_frame_budget(in.last_frame_seconds, last_work_seconds_);
  last_work_seconds_ = 0.0;
  if (in.moving) last_motion_ = in.now;
  const bool settling = in.now - last_motion_ < kSettleSeconds;
  double want = scale_;
  if (in.moving || settling) want = moving_scale_;
  else if (scale_ < 1.0 && in.samples >= 1) want = std::min(1.0, scale_ * 2.0);
  int samples = in.samples;
  if (!started_ || in.moving || want != scale_ || in.width != target_w_ || in.height != target_h_) {
    // A first pass that will not end this frame would leave nothing to show: keep the picture.
    const bool paused = in.menu_open || in.yield_to_job;
    const bool whole_pass_now = (in.moving || settling) && !paused;
    step.keep_picture = started_ && in.samples >= 1 && !whole_pass_now;
    step.restart = true;
    scale_ = want;
    target_w_ = in.width;
    target_h_ = in.height;
    started_ = true;
    samples = 0;
  }
  step.scale = scale_;
  step.budget = budget_;
  if (!in.menu_open && !in.yield_to_job && samples < sample_cap())
    step.work = in.moving || settling ? ProgressiveStep::Work::WholePass : ProgressiveStep::Work::Budgeted;
  return step;
}

void ProgressiveState::pass_done(double pass_seconds, double last_frame_seconds) {
  const double previous = last_pass_seconds_;
  last_pass_seconds_ = pass_seconds;
  if (!fixed_moving_scale_)
    moving_scale_ = adapted_moving_scale(scale_, last_pass_seconds_, last_frame_seconds, previous);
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

void PresentedFrames::add(Kind kind, double frame_seconds) {
  ++frames_[kind];
  seconds_[kind] += frame_seconds;
}

double PresentedFrames::fps(Kind kind) const {
  return seconds_[kind] > 0.0 ? static_cast<double>(frames_[kind]) / seconds_[kind] : 0.0;
}

std::string PresentedFrames::report() const {
  char line[256];
  std::snprintf(line, sizeof line,
                "presented fps: still %.1f (%lld frames), moving %.1f (%lld frames), while a screenshot renders %.1f "
                "(%lld frames)",
                fps(Still), frames_[Still], fps(Moving), frames_[Moving], fps(Screenshot), frames_[Screenshot]);
  return line;
}

}  // namespace fx::editor
