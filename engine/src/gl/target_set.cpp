// SPDX-License-Identifier: MIT
#include "gl/target_set.h"

#include <stdexcept>
#include <string>

#include "fx/gl_context.h"

namespace fx::gl {

TargetSet::~TargetSet() { release(); }

void TargetSet::release() {
  if (framebuffer_ != 0) glDeleteFramebuffers(1, &framebuffer_);
  framebuffer_ = 0;
  for (RenderTarget& layer : layers_) layer.release();
  count_ = 0;
}

void TargetSet::abandon() {
  framebuffer_ = 0;
  for (RenderTarget& layer : layers_) layer.abandon();
  count_ = 0;
}

void TargetSet::ensure(int width, int height, int count) {
  if (count < 1 || count > kMaxLayers) throw std::invalid_argument("TargetSet: 1 to 4 layers");
  if (allocated() && count == count_ && layers_[0].width() == width && layers_[0].height() == height) return;
  release();
  GLenum buffers[kMaxLayers];
  glCreateFramebuffers(1, &framebuffer_);
  for (int i = 0; i < count; ++i) {
    RenderTarget& layer = layers_[static_cast<size_t>(i)];
    layer.ensure(width, height, GL_RGBA32F);
    glNamedFramebufferTexture(framebuffer_, GL_COLOR_ATTACHMENT0 + i, layer.texture(), 0);
    buffers[i] = GL_COLOR_ATTACHMENT0 + i;
  }
  glNamedFramebufferDrawBuffers(framebuffer_, count, buffers);
  count_ = count;
  if (glCheckNamedFramebufferStatus(framebuffer_, GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
    release();
    throw GlError("cannot make " + std::to_string(count) + " render targets of " + std::to_string(width) + "x" +
                  std::to_string(height) + " drawn at once");
  }
}

void TargetSet::clear() const {
  const float zero[4] = {0, 0, 0, 0};
  for (int i = 0; i < count_; ++i) glClearNamedFramebufferfv(framebuffer_, GL_COLOR, i, zero);
}

}  // namespace fx::gl
