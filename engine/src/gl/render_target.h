// SPDX-License-Identifier: MIT
#pragma once
// A colour texture with a framebuffer around it: the accumulation target (RGBA32F, summed by
// additive blending) and the resolve targets the display transform draws into.
#include <epoxy/gl.h>

namespace fx::gl {

class RenderTarget {
 public:
  RenderTarget() = default;
  ~RenderTarget();
  RenderTarget(const RenderTarget&) = delete;
  RenderTarget& operator=(const RenderTarget&) = delete;

  // (Re)allocates only when the size or format changes. Throws GlError if incomplete.
  void ensure(int width, int height, GLenum internal_format);
  void release();
  // Forgets the texture and framebuffer without deleting them: their context is gone.
  void abandon();

  GLuint framebuffer() const { return framebuffer_; }
  GLuint texture() const { return texture_; }
  int width() const { return width_; }
  int height() const { return height_; }
  bool allocated() const { return framebuffer_ != 0; }

 private:
  GLuint framebuffer_ = 0;
  GLuint texture_ = 0;
  int width_ = 0, height_ = 0;
  GLenum format_ = 0;
};

}  // namespace fx::gl
