#pragma once
// The fractal behind the panels, accumulated a frame budget at a time: while the camera moves,
// one whole pass at a reduced resolution per frame; when still, back to full resolution in
// doublings, each pass drawn in pieces over as many frames as it takes, up to the sample cap.
// The window always shows the latest picture that has a complete pass: a pass in progress at a
// new resolution stays off screen until its first pass ends, and later passes show per pixel
// (the accumulation's alpha counts each pixel's samples).
#include <epoxy/gl.h>

#include <chrono>

#include "fx/renderer.h"
#include "model/progressive_schedule.h"

namespace fx::viewer {

class ProgressiveView {
 public:
  // `moving_scale` > 0 fixes the moving resolution; 0 adapts it to ~30 fps.
  ProgressiveView(Renderer& renderer, int max_samples, double moving_scale);
  ~ProgressiveView();
  ProgressiveView(const ProgressiveView&) = delete;
  ProgressiveView& operator=(const ProgressiveView&) = delete;

  struct Frame {
    int width = 0, height = 0;        // the window's framebuffer
    bool moving = false;              // the camera or a param changed: start again
    bool menu_open = false;           // a menu or popup is open: the UI comes first
    bool yield_to_job = false;        // an F12 job has the frame's budget
    double last_frame_seconds = 0.0;  // the whole previous frame
    double time = 0.0;                // fx_time
  };
  // Renders what fits this frame's budget, then draws the picture into framebuffer 0.
  void frame(const Frame& f);
  // Render work done for the frame outside the view (an F12 job step), so the next budget counts it.
  void add_work(double seconds) { last_work_seconds_ += seconds; }
  double budget() const { return budget_; }  // this frame's, for whoever else renders in it

  int samples() const { return renderer_.accumulated_samples(); }
  int sample_cap() const { return scale_ < 1.0 ? 1 : max_samples_; }
  int target_width() const { return target_w_; }
  int target_height() const { return target_h_; }
  double scale() const { return scale_; }
  double moving_scale() const { return moving_scale_; }
  bool still_done() const { return scale_ >= 1.0 && samples() >= max_samples_; }
  const editor::ProgressiveStats& stats() const { return stats_; }

 private:
  using Clock = std::chrono::steady_clock;
  void keep_picture(int width, int height);
  void present(int width, int height);

  Renderer& renderer_;
  int max_samples_;
  bool fixed_moving_scale_;
  double scale_ = 1.0;
  double moving_scale_ = 0.25;
  double budget_ = editor::kMaxFrameBudget;
  double last_work_seconds_ = 0.0;
  double last_pass_seconds_ = 0.0;
  Clock::time_point last_motion_ = Clock::now();
  int target_w_ = 0, target_h_ = 0;
  bool started_ = false;
  bool needs_resolve_ = false;
  long long full_start_frames_ = -1;  // still frames since the full-resolution start, -1 when not counting
  editor::ProgressiveStats stats_;

  // The last picture, window-sized, kept while a new resolution's first pass is drawn.
  GLuint kept_texture_ = 0, kept_framebuffer_ = 0;
  int kept_w_ = 0, kept_h_ = 0;
  bool kept_valid_ = false;
  int resolved_samples_ = -1;
  Clock::time_point last_resolve_ = Clock::now();
};

}  // namespace fx::viewer
