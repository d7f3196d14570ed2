// The probe program: everything the generated shader declares before its entry point, plus a
// main() that writes fx_scene(point).d for pixel i of a kPoints x 1 float target.
#include "viewer/distance_probe.h"

#include <epoxy/gl.h>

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
}  // namespace

DistanceProbe::~DistanceProbe() {
  release_program();
  if (framebuffer_) glDeleteFramebuffers(1, &framebuffer_);
  if (texture_) glDeleteTextures(1, &texture_);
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
                         "uniform vec3 fx_probe_points[" + std::to_string(kPoints) + "];\n"
                         "void main() { fx_out = vec4(fx_scene(fx_probe_points[int(gl_FragCoord.x)]).d, 0.0, 0.0, 1.0); }\n";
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
    glGenTextures(1, &texture_);
    glBindTexture(GL_TEXTURE_2D, texture_);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, kPoints, 1, 0, GL_RGBA, GL_FLOAT, nullptr);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glBindTexture(GL_TEXTURE_2D, 0);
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
  GLint fb = 0, viewport[4], program = 0, vao = 0;
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &fb);
  glGetIntegerv(GL_VIEWPORT, viewport);
  glGetIntegerv(GL_CURRENT_PROGRAM, &program);
  glGetIntegerv(GL_VERTEX_ARRAY_BINDING, &vao);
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
  float xyz[kPoints * 3] = {};
  const int n = static_cast<int>(std::min<size_t>(points.size(), kPoints));
  for (int i = 0; i < n; ++i)
    for (int c = 0; c < 3; ++c) xyz[i * 3 + c] = static_cast<float>(points[i][c]);
  glUniform3fv(glGetUniformLocation(program_, "fx_probe_points"), kPoints, xyz);
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
  glViewport(0, 0, kPoints, 1);
  glBindVertexArray(vertex_array_);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  float rgba[kPoints * 4] = {};
  glReadPixels(0, 0, kPoints, 1, GL_RGBA, GL_FLOAT, rgba);
  glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(fb));
  glViewport(viewport[0], viewport[1], viewport[2], viewport[3]);
  glUseProgram(static_cast<GLuint>(program));
  glBindVertexArray(static_cast<GLuint>(vao));
  if (blend) glEnable(GL_BLEND);
  if (scissor) glEnable(GL_SCISSOR_TEST);
  std::vector<float> out;
  for (int i = 0; i < n; ++i) out.push_back(rgba[i * 4]);
  return out;
}

}  // namespace fx::viewer
