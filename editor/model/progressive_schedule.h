// SPDX-License-Identifier: MIT
#pragma once
// The viewer's render budget, with no GL: how much of a UI frame the progressive accumulation
// (or an F12 job) may spend, the resolution that keeps a moving camera fluid, and the numbers the
// viewer reports about it in test mode (tests assert on them; docs/PERFORMANCE.md quotes them).
#include <string>

namespace fx::editor {

// A still frame's render work: what a target frame leaves after the rest of the last frame
// (events, UI, resolve, present), at least a fifth of that rest, within [kMinFrameBudget,
// kMaxFrameBudget]. The target is 36 fps so that the frames actually presented stay above 30:
// a budget aimed at exactly 1/30 s lands at 28-29 fps, as each frame's rest varies and a pass
// runs a little over what it was measured to cost.
inline constexpr double kTargetFrameSeconds = 1.0 / 36.0;
inline constexpr double kMinFrameBudget = 0.004;
inline constexpr double kMaxFrameBudget = 0.012;
double still_frame_budget(double last_frame_seconds, double last_render_seconds);

// While moving, one whole pass at a reduced scale per frame: the pass gets what the rest of a
// target frame leaves; pixels per second measured at `scale` give the scale that fits, rounded to
// 1/64 within [1/16, 1/2].
double adapted_moving_scale(double scale, double pass_seconds, double last_frame_seconds, double previous_pass_seconds);

// The progressive display's state, with no GL (ProgressiveView carries it out on the renderer):
// while the camera moves, one whole pass at a reduced scale per frame; when still, back to full
// resolution in doublings (each pass drawn a budget at a time), up to the sample cap.
struct ProgressiveFrame {
  int width = 0, height = 0;        // the window's framebuffer
  bool moving = false;              // the camera or a param changed: start again
  bool menu_open = false;           // a menu or popup is open: the UI comes first
  bool yield_to_job = false;        // an F12 job has the frame's budget
  double last_frame_seconds = 0.0;  // the whole previous frame
};
struct ProgressiveInput : ProgressiveFrame {
  double now = 0.0;  // seconds on a steady clock
  int samples = 0;   // passes accumulated so far at the current scale
};
struct ProgressiveStep {
  enum class Work { None, WholePass, Budgeted };
  bool restart = false;       // begin a new accumulation at `scale` of the window
  bool keep_picture = false;  // ...first keeping the current picture on screen (its first pass will not end now)
  double scale = 1.0;
  Work work = Work::None;
  double budget = 0.0;  // seconds of render work this frame may spend (Budgeted)
};
class ProgressiveState {
 public:
  // Motion this recent still counts as moving: a drag's pauses between events are not a stop.
  static constexpr double kSettleSeconds = 0.12;
  // `moving_scale` > 0 fixes the moving resolution; 0 adapts it to the target frame rate.
  ProgressiveState(int max_samples, double moving_scale);
  ProgressiveStep plan(const ProgressiveInput& in);
  // After a whole pass: the moving scale adapts to what the pass cost.
  void pass_done(double pass_seconds, double last_frame_seconds);
  // Render work done in the frame (the view's own, an F12 job step), so the next budget counts it.
  void add_work(double seconds) { last_work_seconds_ += seconds; }

  double scale() const { return scale_; }
  double moving_scale() const { return moving_scale_; }
  double budget() const { return budget_; }
  int sample_cap() const { return scale_ < 1.0 ? 1 : max_samples_; }
  int max_samples() const { return max_samples_; }
  int target_width() const { return target_w_; }
  int target_height() const { return target_h_; }
  bool still_done(int samples) const { return scale_ >= 1.0 && samples >= max_samples_; }

 private:
  int max_samples_;
  bool fixed_moving_scale_;
  double scale_ = 1.0;
  double moving_scale_ = 0.25;
  double budget_ = kMaxFrameBudget;
  double last_work_seconds_ = 0.0;
  double last_pass_seconds_ = 0.0;
  double last_motion_ = -1e9;
  int target_w_ = 0, target_h_ = 0;
  bool started_ = false;
};

// What still frames did, for the test-mode report.
struct ProgressiveStats {
  long long still_frames = 0;                 // frames with still render work
  double max_still_work = 0.0;                // seconds, the largest render work of one still frame
  double max_budget = 0.0;                    // the largest budget a still frame had
  int full_samples = 0;                       // full-resolution samples reached
  long long frames_to_first_full_sample = 0;  // still frames from the full-resolution start to its first sample
  long long paused_frames = 0;                // frames that skipped render work for an open menu or popup

  void record_still(double work_seconds, double budget_seconds);
  std::string report(double slowest_draw_seconds) const;  // one line
};

// Presented frames per second by what the frame was doing, for the benchmark script.
class PresentedFrames {
 public:
  enum Kind { Still, Moving, Screenshot, kKinds };
  void add(Kind kind, double frame_seconds);
  double fps(Kind kind) const;
  long long frames(Kind kind) const { return frames_[kind]; }
  std::string report() const;  // one line

 private:
  long long frames_[kKinds] = {0, 0, 0};
  double seconds_[kKinds] = {0, 0, 0};
};

}  // namespace fx::editor
