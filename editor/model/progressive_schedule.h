#pragma once
// The viewer's render budget, with no GL: how much of a UI frame the progressive accumulation
// (or an F12 job) may spend, the resolution that keeps a moving camera fluid, and the numbers the
// viewer reports about it in test mode (tests assert on them; docs/PERFORMANCE.md quotes them).
#include <string>

namespace fx::editor {

// A still frame's render work: what a 30 fps frame leaves after the rest of the last frame
// (events, UI, resolve, present), at least a fifth of that rest, within [kMinFrameBudget,
// kMaxFrameBudget].
inline constexpr double kTargetFrameSeconds = 1.0 / 30.0;
inline constexpr double kMinFrameBudget = 0.004;
inline constexpr double kMaxFrameBudget = 0.012;
double still_frame_budget(double last_frame_seconds, double last_render_seconds);

// While moving, one whole pass at a reduced scale per frame: the pass gets what the rest of a
// 30 fps frame leaves; pixels per second measured at `scale` give the scale that fits, rounded to
// 1/64 within [1/16, 1/2].
double adapted_moving_scale(double scale, double pass_seconds, double last_frame_seconds, double previous_pass_seconds);

// What still frames did, for the test-mode report.
struct ProgressiveStats {
  long long still_frames = 0;       // frames with still render work
  double max_still_work = 0.0;      // seconds, the largest render work of one still frame
  double max_budget = 0.0;          // the largest budget a still frame had
  int full_samples = 0;             // full-resolution samples reached
  long long frames_to_first_full_sample = 0;  // still frames from the full-resolution start to its first sample
  long long paused_frames = 0;      // frames that skipped render work for an open menu or popup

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
