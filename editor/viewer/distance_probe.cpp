// The probe program: everything the generated shader declares before its entry point, plus a
// main() that writes fx_scene(point).d for pixel i of a kPoints x 1 float target; the points come
// in a kPoints x 1 float texture (a uniform array that large would crowd the scene's uniforms).
#include "viewer/distance_probe.h"

#include <epoxy/gl.h>

#include <algorithm>

namespace fx::viewer {

namespace {
GLuint compile(GLenum kind, const std::string& source) {
  GLuint s = glCreateShader(kind);
  const char* text = source.c_str();
  glShaderSource(s, 1, &text, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    glDeleteShader(s);
    return 0;
  }
  return s;
}
// A width x 1 RGBA32F texture read texel by texel (no filtering).
GLuint float_row_texture(int width) {
  GLuint t = 0;
  glGenTextures(1, &t);
  glBindTexture(GL_TEXTURE_2D, t);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, width, 1, 0, GL_RGBA, GL_FLOAT, nullptr);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glBindTexture(GL_TEXTURE_2D, 0);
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
}

bool DistanceProbe::set_shader(const GeneratedShader& shader) {
  release_program();
  params_.clear();
  auto entry = shader.source.find("// ---- entry point");
  if (entry == std::string::npos) return false;
  std::string fragment = shader.source.substr(0, entry) +
                         "uniform sampler2D fx_probe_points;\n"
                         "void main() {\n"
                         "  vec3 p = texelFetch(fx_probe_points, ivec2(int(gl_FragCoord.x), 0), 0).xyz;\n"
                         "  fx_out = vec4(fx_scene(p).d, 0.0, 0.0, 1.0);\n"
                         "}\n";
  const std::string vertex =
      "#version 450 core\nvoid main() { vec2 p = vec2((gl_VertexID << 1) & 2, gl_VertexID & 2); gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0); }\n";
  GLuint vs = compile(GL_VERTEX_SHADER, vertex), fs = compile(GL_FRAGMENT_SHADER, fragment);
  if (!vs || !fs) {
    if (vs) glDeleteShader(vs);
    if (fs) glDeleteShader(fs);
    return false;
  }
  program_ = glCreateProgram();
  glAttachShader(program_, vs);
  glAttachShader(program_, fs);
  glLinkProgram(program_);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = 0;
  glGetProgramiv(program_, GL_LINK_STATUS, &ok);
  if (!ok) {
    release_program();
    return false;
  }
  if (!framebuffer_) {
    texture_ = float_row_texture(kPoints);
    points_texture_ = float_row_texture(kPoints);
    glGenFramebuffers(1, &framebuffer_);
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, texture_, 0);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glGenVertexArrays(1, &vertex_array_);
  }
  for (const auto& p : shader.params) params_[p.uniform] = {p.type, p.value};
  return true;
}

void DistanceProbe::set_param(const std::string& uniform, const std::vector<double>& value) {
  auto it = params_.find(uniform);
  if (it != params_.end()) it->second.second = value;
}

std::vector<float> DistanceProbe::distances(const std::vector<std::array<double, 3>>& points) {
  if (!program_ || points.empty()) return {};
  GLint fb = 0, viewport[4], program = 0, vao = 0, active_texture = 0, texture = 0;
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &fb);
  glGetIntegerv(GL_VIEWPORT, viewport);
  glGetIntegerv(GL_CURRENT_PROGRAM, &program);
  glGetIntegerv(GL_VERTEX_ARRAY_BINDING, &vao);
  glGetIntegerv(GL_ACTIVE_TEXTURE, &active_texture);
  glActiveTexture(GL_TEXTURE0);
  glGetIntegerv(GL_TEXTURE_BINDING_2D, &texture);
  GLboolean blend = glIsEnabled(GL_BLEND), scissor = glIsEnabled(GL_SCISSOR_TEST);
  glDisable(GL_BLEND);
  glDisable(GL_SCISSOR_TEST);
  glUseProgram(program_);
  for (const auto& [name, slot] : params_) {
    GLint loc = glGetUniformLocation(program_, name.c_str());
    if (loc < 0) continue;
    const auto& v = slot.second;
    switch (slot.first) {
      case ParamType::Int:
      case ParamType::Bool:
      case ParamType::Enum: glUniform1i(loc, v.empty() ? 0 : static_cast<int>(v[0])); break;
      default:
        if (v.size() == 1) glUniform1f(loc, static_cast<float>(v[0]));
        else if (v.size() == 2) glUniform2f(loc, static_cast<float>(v[0]), static_cast<float>(v[1]));
        else if (v.size() == 3) glUniform3f(loc, static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2]));
        else if (v.size() == 4)
          glUniform4f(loc, static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2]), static_cast<float>(v[3]));
    }
  }
  glUniform1i(glGetUniformLocation(program_, "fx_probe_points"), 0);
  glBindTexture(GL_TEXTURE_2D, points_texture_);
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
  glViewport(0, 0, kPoints, 1);
  glBindVertexArray(vertex_array_);
  std::vector<float> out;
  out.reserve(points.size());
  for (size_t at = 0; at < points.size(); at += kPoints)
    draw_batch(points.data() + at, static_cast<int>(std::min<size_t>(points.size() - at, kPoints)), out);
  glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(fb));
  glViewport(viewport[0], viewport[1], viewport[2], viewport[3]);
  glUseProgram(static_cast<GLuint>(program));
  glBindVertexArray(static_cast<GLuint>(vao));
  glBindTexture(GL_TEXTURE_2D, static_cast<GLuint>(texture));
  glActiveTexture(static_cast<GLenum>(active_texture));
  if (blend) glEnable(GL_BLEND);
  if (scissor) glEnable(GL_SCISSOR_TEST);
  return out;
}

void DistanceProbe::draw_batch(const std::array<double, 3>* points, int n, std::vector<float>& out) {
  std::vector<float> xyzw(kPoints * 4, 0.0f);
  for (int i = 0; i < n; ++i)
    for (int c = 0; c < 3; ++c) xyzw[i * 4 + c] = static_cast<float>(points[i][c]);
  glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, kPoints, 1, GL_RGBA, GL_FLOAT, xyzw.data());
  glDrawArrays(GL_TRIANGLES, 0, 3);
  std::vector<float> rgba(kPoints * 4, 0.0f);
  glReadPixels(0, 0, n, 1, GL_RGBA, GL_FLOAT, rgba.data());
  for (int i = 0; i < n; ++i) out.push_back(rgba[i * 4]);
}

}  // namespace fx::viewer
