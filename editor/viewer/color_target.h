// SPDX-License-Identifier: MIT
#pragma once
// An RGBA8 texture with a framebuffer drawing into it, the size of the window: the kept still
// frame (progressive_view.cpp) and the panel layer (ui_layer.cpp) are both one.
#include <epoxy/gl.h>

namespace fx::viewer {

inline void create_color_target(int width, int height, GLuint& texture, GLuint& framebuffer) {
  glCreateTextures(GL_TEXTURE_2D, 1, &texture);
  glTextureStorage2D(texture, 1, GL_RGBA8, width, height);
  glCreateFramebuffers(1, &framebuffer);
  glNamedFramebufferTexture(framebuffer, GL_COLOR_ATTACHMENT0, texture, 0);
}

}  // namespace fx::viewer
