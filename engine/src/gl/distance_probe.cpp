// SPDX-License-Identifier: MIT
// DistanceProbe (fx/distance_probe.h): the graph's probe-target program, linked with the
// engine's full-screen vertex shader, drawn into a kPoints x 1 float target per batch of points.
#include "fx/distance_probe.h"

#include <epoxy/gl.h>

#include <algorithm>

#include "fx/gl_context.h"
#include "fx/renderer.h"
#include "gl/gl_program.h"
#include "gl/gl_state_guard.h"

namespace fx {

namespace {
// A width x 1 RGBA32F texture read texel by texel (no filtering).
GLuint float_row_texture(int width) {
  GLuint t = 0;
  glCreateTextures(GL_TEXTURE_2D, 1, &t);
  glTextureStorage2D(t, 1, GL_RGBA32F, width, 1);
  glTextureParameteri(t, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTextureParameteri(t, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  return t;
}
}  // namespace

DistanceProbe::~DistanceProbe() {
  release_program();
  if (framebuffer_) glDeleteFramebuffers(1, &framebuffer_);
  if (texture_) glDeleteTextures(1, &texture_);
  if (points_texture_) glDeleteTextures(1, &points_texture_);
  if (vertex_array_) glDeleteVertexArrays(1, &vertex_array_);
}

void DistanceProbe::release_program() {
  if (program_) glDeleteProgram(program_);
  program_ = 0;
  source_.clear();
}

bool DistanceProbe::set_graph(const Graph& graph, const NodeLibrary& library) {
  try {
    const GeneratedShader shader = generate_shader(graph, library, {Target::Probe, false});
    // A rebuild that leaves the field alone (a colour or light enum, a link between shading
    // nodes) keeps the program: on llvmpipe a link is a compile of its own on the UI thread.
    if (!program_ || !same_program(source_, shader.source)) {
      release_program();
      program_ = gl::link_full_screen_program(shader);
      source_ = shader.source;
      ++links_;
    }
    params_.clear();
    for (const auto& p : shader.params) params_[p.uniform] = p.value;
  } catch (const InputError&) {  // a bad graph or a refused shader (ShaderBuildError)
    release_program();
    params_.clear();
    return false;  // the viewer reports the graph's problems from its own rebuild
  } catch (const GlError&) {
    release_program();
    params_.clear();
    return false;
  }
  if (!framebuffer_) {
    texture_ = float_row_texture(kPoints);
    points_texture_ = float_row_texture(kPoints);
    glCreateFramebuffers(1, &framebuffer_);
    glNamedFramebufferTexture(framebuffer_, GL_COLOR_ATTACHMENT0, texture_, 0);
    glCreateVertexArrays(1, &vertex_array_);
  }
  return true;
}

void DistanceProbe::set_param(const std::string& uniform, const std::vector<double>& value) {
  auto it = params_.find(uniform);
  if (it != params_.end()) it->second = value;
}

std::vector<float> DistanceProbe::distances(const std::vector<std::array<double, 3>>& points) {
  if (!program_ || points.empty()) return {};
  gl::GlStateGuard guard;
  glDisable(GL_BLEND);
  const auto uniforms = gl::active_uniforms(program_);
  for (const auto& [name, value] : params_) {
    auto it = uniforms.find(name);
    if (it != uniforms.end()) gl::write_uniform(program_, it->second, name, value);
  }
  glProgramUniform1i(program_, glGetUniformLocation(program_, "fx_probe_points"), 0);
  glUseProgram(program_);
  glBindTextureUnit(0, points_texture_);
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
  glViewport(0, 0, kPoints, 1);
  glBindVertexArray(vertex_array_);
  std::vector<float> out;
  out.reserve(points.size());
  for (size_t at = 0; at < points.size(); at += kPoints)
    draw_batch(points.data() + at, static_cast<int>(std::min<size_t>(points.size() - at, kPoints)), out);
  return out;
}

void DistanceProbe::draw_batch(const std::array<double, 3>* points, int n, std::vector<float>& out) {
  std::vector<float> xyzw(kPoints * 4, 0.0f);
  for (int i = 0; i < n; ++i)
    for (int c = 0; c < 3; ++c) xyzw[i * 4 + c] = static_cast<float>(points[i][c]);
  glTextureSubImage2D(points_texture_, 0, 0, 0, kPoints, 1, GL_RGBA, GL_FLOAT, xyzw.data());
  glDrawArrays(GL_TRIANGLES, 0, 3);
  std::vector<float> rgba(kPoints * 4, 0.0f);
  glReadPixels(0, 0, n, 1, GL_RGBA, GL_FLOAT, rgba.data());
  for (int i = 0; i < n; ++i) out.push_back(rgba[i * 4]);
}

}  // namespace fx
