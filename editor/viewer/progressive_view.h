// SPDX-License-Identifier: MIT
#pragma once
// The fractal behind the panels, accumulated a frame budget at a time: while the camera moves,
// one whole pass at a reduced resolution per frame; when still, back to full resolution in
// doublings, each pass drawn in pieces over as many frames as it takes, up to the sample cap.
// The window always shows the latest picture that has a complete pass: a pass in progress at a
// new resolution stays off screen until its first pass ends, and later passes show per pixel
// (the accumulation's alpha counts each pixel's samples).
#include <epoxy/gl.h>

#include <chrono>
#include <cstdint>

#include "fx/renderer.h"
#include "model/progressive_schedule.h"

namespace fx::viewer {

// Carries out editor::ProgressiveState's plan on the renderer. A specialised (baked) shader for the
// still picture would swap in where a still full-resolution accumulation restarts (frame()).
class ProgressiveView {
 public:
  // `moving_scale` > 0 fixes the moving resolution; 0 adapts it to ~30 fps.
  ProgressiveView(Renderer& renderer, int max_samples, double moving_scale);
  ~ProgressiveView();
  ProgressiveView(const ProgressiveView&) = delete;
  ProgressiveView& operator=(const ProgressiveView&) = delete;

  struct Frame : editor::ProgressiveFrame {
    double time = 0.0;  // fx_time
    ImageFrame image;   // where the render's frame lies in the window (a change needs `moving`)
  };
  // Renders what fits this frame's budget and decides what present() shows.
  void frame(const Frame& f);
  // Draws the picture into `target` (window-sized). Once per frame, after frame(), unless the
  // serial says the picture is the one the caller already has.
  void present(GLuint target);
  std::uint64_t picture_serial() const { return serial_; }
  bool has_picture() const { return present_w_ > 0 && present_h_ > 0; }
  // Render work done for the frame outside the view (an F12 job step), so the next budget counts it.
  void add_work(double seconds) { state_.add_work(seconds); }
  double budget() const { return state_.budget(); }  // this frame's, for whoever else renders in it

  int samples() const { return renderer_.accumulated_samples(); }
  int sample_cap() const { return state_.sample_cap(); }
  int target_width() const { return state_.target_width(); }
  int target_height() const { return state_.target_height(); }
  double scale() const { return state_.scale(); }
  double moving_scale() const { return state_.moving_scale(); }
  bool still_done() const { return state_.still_done(samples()); }
  const editor::ProgressiveStats& stats() const { return stats_; }

 private:
  using Clock = std::chrono::steady_clock;
  enum class Source { Black, Display, Kept };
  void keep_picture(int width, int height);
  void plan_present(int width, int height);

  Renderer& renderer_;
  editor::ProgressiveState state_;
  bool needs_resolve_ = false;
  long long full_start_frames_ = -1;  // still frames since the full-resolution start, -1 when not counting
  editor::ProgressiveStats stats_;

  // The last picture, window-sized, kept while a new resolution's first pass is drawn.
  GLuint kept_texture_ = 0, kept_framebuffer_ = 0;
  int kept_w_ = 0, kept_h_ = 0;
  bool kept_valid_ = false;
  int resolved_samples_ = -1;
  bool kept_changed_ = false;
  // What present() shows this frame.
  Source source_ = Source::Black;
  bool resolve_due_ = false;
  int present_w_ = 0, present_h_ = 0;
  std::uint64_t serial_ = 0;
  Clock::time_point last_resolve_ = Clock::now();
};

}  // namespace fx::viewer
