// SPDX-License-Identifier: MIT
#include "viewer/progressive_view.h"

#include <algorithm>
#include <cmath>

#include "viewer/color_target.h"

namespace fx::viewer {

namespace {

double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

constexpr double kResolveInterval = 0.2;

}  // namespace

ProgressiveView::ProgressiveView(Renderer& renderer, int max_samples, double moving_scale)
    : renderer_(renderer), state_(max_samples, moving_scale) {}

ProgressiveView::~ProgressiveView() {
  if (kept_framebuffer_ != 0) glDeleteFramebuffers(1, &kept_framebuffer_);
  if (kept_texture_ != 0) glDeleteTextures(1, &kept_texture_);
}

void ProgressiveView::frame(const Frame& f) {
  if (f.width <= 0 || f.height <= 0) {
    present_w_ = present_h_ = 0;
    return;
  }
  const double now = std::chrono::duration<double>(Clock::now().time_since_epoch()).count();
  const editor::ProgressiveStep step = state_.plan({f, now, samples()});
  if (step.restart) {
    if (step.keep_picture) keep_picture(f.width, f.height);
    renderer_.begin_accumulation(std::max(1, static_cast<int>(f.width * step.scale)),
                                 std::max(1, static_cast<int>(f.height * step.scale)), f.time, f.image);
    resolved_samples_ = -1;
    full_start_frames_ = step.scale >= 1.0 ? 0 : -1;
  }
  if (f.menu_open) ++stats_.paused_frames;
  if (step.work != editor::ProgressiveStep::Work::None) {
    const auto t0 = Clock::now();
    if (step.work == editor::ProgressiveStep::Work::WholePass) {
      // A whole pass: the scale is chosen so that it fits the frame.
      renderer_.add_sample();
      glFinish();
      state_.pass_done(seconds_since(t0), f.last_frame_seconds);
    } else {
      // Draws sized to the whole budget: each draw waits for the GPU to be timed, and on a CPU
      // rasteriser that wait costs more than the pixels of a small piece.
      renderer_.advance_accumulation(step.budget, step.budget, sample_cap());
      stats_.record_still(seconds_since(t0), step.budget);
      if (full_start_frames_ >= 0) {
        ++full_start_frames_;
        if (samples() >= 1) {
          if (stats_.frames_to_first_full_sample == 0) stats_.frames_to_first_full_sample = full_start_frames_;
          full_start_frames_ = -1;
        }
      }
      if (step.scale >= 1.0) stats_.full_samples = std::max(stats_.full_samples, samples());
    }
    state_.add_work(seconds_since(t0));
    needs_resolve_ = true;
  }
  plan_present(f.width, f.height);
}

void ProgressiveView::keep_picture(int width, int height) {
  if (kept_w_ != width || kept_h_ != height) {
    if (kept_framebuffer_ != 0) glDeleteFramebuffers(1, &kept_framebuffer_);
    if (kept_texture_ != 0) glDeleteTextures(1, &kept_texture_);
    create_color_target(width, height, kept_texture_, kept_framebuffer_);
    kept_w_ = width;
    kept_h_ = height;
  }
  glBindFramebuffer(GL_FRAMEBUFFER, kept_framebuffer_);
  glViewport(0, 0, width, height);
  if (needs_resolve_) renderer_.resolve_to_bound_framebuffer();
  else renderer_.show_to_bound_framebuffer();
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  needs_resolve_ = false;
  kept_valid_ = true;
  kept_changed_ = true;
}

// What present() will show, decided once per frame: the picture's serial moves when that differs
// from the last frame's (a resolve is due, the source or the size changed), so an unchanged
// picture need not be drawn again.
void ProgressiveView::plan_present(int width, int height) {
  Source source = Source::Black;
  resolve_due_ = false;
  if (samples() >= 1) {
    source = Source::Display;
    // Each pixel's mean moves little between frames once it has samples: resolving a few times a
    // second (and when a pass ends) is enough, and a full-resolution resolve costs on a CPU.
    const bool pass_ended = samples() != resolved_samples_;
    resolve_due_ = needs_resolve_ && (pass_ended || seconds_since(last_resolve_) >= kResolveInterval);
  } else if (kept_valid_ && kept_w_ == width && kept_h_ == height) {
    source = Source::Kept;
  }
  if (resolve_due_ || source != source_ || width != present_w_ || height != present_h_ || kept_changed_) ++serial_;
  source_ = source;
  present_w_ = width;
  present_h_ = height;
  kept_changed_ = false;
}

void ProgressiveView::present(GLuint target) {
  glBindFramebuffer(GL_FRAMEBUFFER, target);
  glViewport(0, 0, present_w_, present_h_);
  if (source_ == Source::Display) {
    if (resolve_due_) {
      renderer_.resolve_to_bound_framebuffer();
      needs_resolve_ = false;
      resolved_samples_ = samples();
      last_resolve_ = Clock::now();
      resolve_due_ = false;
    } else {
      renderer_.show_to_bound_framebuffer();
    }
  } else if (source_ == Source::Kept) {
    glBlitNamedFramebuffer(kept_framebuffer_, target, 0, 0, present_w_, present_h_, 0, 0, present_w_, present_h_,
                           GL_COLOR_BUFFER_BIT, GL_NEAREST);
  } else {
    const float black[4] = {0, 0, 0, 1};
    glClearBufferfv(GL_COLOR, 0, black);
  }
}

}  // namespace fx::viewer
