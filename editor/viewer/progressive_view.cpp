#include "viewer/progressive_view.h"

#include <algorithm>
#include <cmath>

namespace fx::viewer {

namespace {

double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

// Motion this recent still counts as moving: a drag's pauses between events are not a stop.
constexpr double kSettleSeconds = 0.12;
constexpr double kResolveInterval = 0.2;

}  // namespace

ProgressiveView::ProgressiveView(Renderer& renderer, int max_samples, double moving_scale)
    : renderer_(renderer), max_samples_(std::max(1, max_samples)), fixed_moving_scale_(moving_scale > 0.0) {
  if (fixed_moving_scale_) moving_scale_ = moving_scale;
}

ProgressiveView::~ProgressiveView() {
  if (kept_framebuffer_ != 0) glDeleteFramebuffers(1, &kept_framebuffer_);
  if (kept_texture_ != 0) glDeleteTextures(1, &kept_texture_);
}

void ProgressiveView::frame(const Frame& f) {
  if (f.width <= 0 || f.height <= 0) return;
  budget_ = editor::still_frame_budget(f.last_frame_seconds, last_work_seconds_);
  last_work_seconds_ = 0.0;
  if (f.moving) last_motion_ = Clock::now();
  const bool settling = seconds_since(last_motion_) < kSettleSeconds;
  double want = scale_;
  if (f.moving || settling) want = moving_scale_;
  else if (scale_ < 1.0 && samples() >= 1) want = std::min(1.0, scale_ * 2.0);
  if (!started_ || f.moving || want != scale_ || f.width != target_w_ || f.height != target_h_) {
    // A first pass that will not end this frame would leave nothing to show: keep the picture.
    const bool paused = f.menu_open || f.yield_to_job;
    const bool whole_pass_now = (f.moving || settling) && !paused;
    if (started_ && samples() >= 1 && !whole_pass_now) keep_picture(f.width, f.height);
    scale_ = want;
    target_w_ = f.width;
    target_h_ = f.height;
    renderer_.begin_accumulation(std::max(1, static_cast<int>(f.width * scale_)),
                                 std::max(1, static_cast<int>(f.height * scale_)), f.time);
    started_ = true;
    resolved_samples_ = -1;
    full_start_frames_ = scale_ >= 1.0 ? 0 : -1;
  }
  if (f.menu_open) ++stats_.paused_frames;
  if (!f.menu_open && !f.yield_to_job && samples() < sample_cap()) {
    const auto t0 = Clock::now();
    if (f.moving || settling) {
      // A whole pass: the scale is chosen so that it fits the frame.
      renderer_.add_sample();
      glFinish();
      const double previous = last_pass_seconds_;
      last_pass_seconds_ = seconds_since(t0);
      if (!fixed_moving_scale_) moving_scale_ = editor::adapted_moving_scale(scale_, last_pass_seconds_, f.last_frame_seconds, previous);
    } else {
      // Draws sized to the whole budget: each draw waits for the GPU to be timed, and on a CPU
      // rasteriser that wait costs more than the pixels of a small piece.
      renderer_.advance_accumulation(budget_, budget_, sample_cap());
      stats_.record_still(seconds_since(t0), budget_);
      if (full_start_frames_ >= 0) {
        ++full_start_frames_;
        if (samples() >= 1) {
          if (stats_.frames_to_first_full_sample == 0) stats_.frames_to_first_full_sample = full_start_frames_;
          full_start_frames_ = -1;
        }
      }
      if (scale_ >= 1.0) stats_.full_samples = std::max(stats_.full_samples, samples());
    }
    last_work_seconds_ += seconds_since(t0);
    needs_resolve_ = true;
  }
  present(f.width, f.height);
}

void ProgressiveView::keep_picture(int width, int height) {
  if (kept_w_ != width || kept_h_ != height) {
    if (kept_framebuffer_ != 0) glDeleteFramebuffers(1, &kept_framebuffer_);
    if (kept_texture_ != 0) glDeleteTextures(1, &kept_texture_);
    glCreateTextures(GL_TEXTURE_2D, 1, &kept_texture_);
    glTextureStorage2D(kept_texture_, 1, GL_RGBA8, width, height);
    glCreateFramebuffers(1, &kept_framebuffer_);
    glNamedFramebufferTexture(kept_framebuffer_, GL_COLOR_ATTACHMENT0, kept_texture_, 0);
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
}

void ProgressiveView::present(int width, int height) {
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glViewport(0, 0, width, height);
  if (samples() >= 1) {
    // Each pixel's mean moves little between frames once it has samples: resolving a few times a
    // second (and when a pass ends) is enough, and a full-resolution resolve costs on a CPU.
    const bool pass_ended = samples() != resolved_samples_;
    if (needs_resolve_ && (pass_ended || seconds_since(last_resolve_) >= kResolveInterval)) {
      renderer_.resolve_to_bound_framebuffer();
      needs_resolve_ = false;
      resolved_samples_ = samples();
      last_resolve_ = Clock::now();
    } else {
      renderer_.show_to_bound_framebuffer();
    }
  } else if (kept_valid_ && kept_w_ == width && kept_h_ == height) {
    glBlitNamedFramebuffer(kept_framebuffer_, 0, 0, 0, width, height, 0, 0, width, height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  } else {
    const float black[4] = {0, 0, 0, 1};
    glClearBufferfv(GL_COLOR, 0, black);
  }
}

}  // namespace fx::viewer
