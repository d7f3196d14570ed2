// SPDX-License-Identifier: MIT
#pragma once
// Shared by the render tests: one headless GL context per test process, shaders written by
// hand to the renderer contract (so renderer tests do not depend on the node library), and
// graphs rendered through the real code generator.
#include <epoxy/gl.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include <memory>
#include <string>

#include "fx/codegen.h"
#include "fx/gl_context.h"
#include "fx/graph_io.h"
#include "fx/node_library.h"
#include "fx/renderer.h"
#include "test_support.h"

namespace fx::test {

// The context lives for the whole process: making one costs more than most tests.
inline HeadlessGlContext& gl_context() {
  static std::unique_ptr<HeadlessGlContext> context = std::make_unique<HeadlessGlContext>();
  context->make_current();
  return *context;
}

// A contract shader around `shade`, GLSL that defines `vec3 shade(vec2 frag_coord, vec2 res)`
// returning linear colour for one sample. The resolve is the plain mean (no tone map, gamma 1)
// so that coverage can be measured directly.
inline GeneratedShader contract_shader(const std::string& shade, const std::string& uniforms = "") {
  GeneratedShader shader;
  shader.source = R"(#version 450 core
uniform vec2 fx_resolution;
uniform vec2 fx_offset;
uniform float fx_time;
uniform int fx_frame;
uniform int fx_mode;
uniform sampler2D fx_accum;
layout(location = 0) out vec4 fx_out;
)" + uniforms + shade +
                  R"(
void main() {
  if (fx_mode == 1) {
    vec4 sum = texelFetch(fx_accum, ivec2(gl_FragCoord.xy), 0);
    fx_out = vec4(sum.rgb / sum.a, 1.0);
    return;
  }
  fx_out = vec4(shade(gl_FragCoord.xy + fx_offset, fx_resolution), 1.0);
}
)";
  // FNV-1a, as the code generator keys its shaders, so distinct sources get distinct programs.
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : shader.source) h = (h ^ c) * 1099511628211ull;
  shader.hash = h;
  return shader;
}

// The progressive picture as the viewer's window shows it: resolved into a framebuffer of w x h
// (RGBA32F, or the window's RGBA8), read back top-down. The caller's framebuffer stays bound.
inline Image resolve_progressive(Renderer& renderer, int w, int h, GLenum format = GL_RGBA32F) {
  GLuint texture = 0, framebuffer = 0;
  glCreateTextures(GL_TEXTURE_2D, 1, &texture);
  glTextureStorage2D(texture, 1, format, w, h);
  glCreateFramebuffers(1, &framebuffer);
  glNamedFramebufferTexture(framebuffer, GL_COLOR_ATTACHMENT0, texture, 0);
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
  glViewport(0, 0, w, h);
  renderer.resolve_to_bound_framebuffer();
  GLint bound = 0;
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &bound);
  EXPECT_EQ(static_cast<GLuint>(bound), framebuffer) << "the caller's framebuffer stays bound";
  Image shown(w, h);
  std::vector<float> rows(static_cast<size_t>(w) * h * 4);
  glReadPixels(0, 0, w, h, GL_RGBA, GL_FLOAT, rows.data());
  for (int y = 0; y < h; ++y)
    std::copy_n(rows.data() + static_cast<size_t>(y) * w * 4, w * 4, shown.pixel(0, h - 1 - y));
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glDeleteFramebuffers(1, &framebuffer);
  glDeleteTextures(1, &texture);
  return shown;
}

inline GeneratedShader shader_for_graph(const std::string& json, Target target = Target::Glsl) {
  const Graph graph = parse_graph(json, "test.json", builtin_library());
  return generate_shader(graph, builtin_library(), {target, target == Target::Shadertoy});
}

inline Image render_shader(const GeneratedShader& shader, int width, int height, int samples, int tile = 0) {
  gl_context();
  Renderer renderer;
  renderer.set_shader(shader);
  RenderSettings settings;
  settings.width = width;
  settings.height = height;
  settings.samples = samples;
  settings.tile_size = tile;
  return renderer.render(settings);
}

// Mean of the red channel: with a white-on-black picture, the covered area in pixels / (w*h).
inline double red_sum(const Image& image, int x0, int y0, int x1, int y1) {
  double sum = 0.0;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) sum += image.pixel(x, y)[0];
  return sum;
}

}  // namespace fx::test
