// SPDX-License-Identifier: MIT
#include "gl/render_target.h"

#include <cstdio>
#include <string>

#include "fx/gl_context.h"

namespace fx::gl {

RenderTarget::~RenderTarget() { release(); }

void RenderTarget::release() {
  if (framebuffer_ != 0) glDeleteFramebuffers(1, &framebuffer_);
  if (texture_ != 0) glDeleteTextures(1, &texture_);
  abandon();
}

void RenderTarget::abandon() {
  framebuffer_ = texture_ = 0;
  width_ = height_ = 0;
  format_ = 0;
}

void RenderTarget::ensure(int width, int height, GLenum internal_format) {
  if (allocated() && width == width_ && height == height_ && internal_format == format_) return;
  release();
  // Direct state access (GL 4.5): nothing here disturbs the caller's bindings.
  glCreateTextures(GL_TEXTURE_2D, 1, &texture_);
  glTextureStorage2D(texture_, 1, internal_format, width, height);
  // texelFetch reads it in the resolve; linear filtering serves the scaled blit to a viewport.
  glTextureParameteri(texture_, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTextureParameteri(texture_, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTextureParameteri(texture_, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTextureParameteri(texture_, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glCreateFramebuffers(1, &framebuffer_);
  glNamedFramebufferTexture(framebuffer_, GL_COLOR_ATTACHMENT0, texture_, 0);
  const GLenum status = glCheckNamedFramebufferStatus(framebuffer_, GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    release();
    throw GlError("cannot make a " + std::to_string(width) + "x" + std::to_string(height) +
                  " render target (framebuffer status 0x" +
                  [&] {
                    char hex[16];
                    std::snprintf(hex, sizeof hex, "%04X", status);
                    return std::string(hex);
                  }() +
                  ")");
  }
  width_ = width;
  height_ = height;
  format_ = internal_format;
}

}  // namespace fx::gl
