// SPDX-License-Identifier: MIT
#include "gl/gl_program.h"

#include <algorithm>
#include <cmath>
#include <regex>
#include <stdexcept>

#include "fx/gl_context.h"
#include "fx/glsl_validator.h"
#include "fx/renderer.h"

namespace fx::gl {
namespace {

// Diagnostics beyond this many add nothing a user can act on.
constexpr size_t kMaxDiagnostics = 20;

std::string shader_log(GLuint shader) {
  GLint length = 0;
  glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
  std::string log(static_cast<size_t>(length > 0 ? length : 0), '\0');
  if (length > 0) glGetShaderInfoLog(shader, length, nullptr, log.data());
  while (!log.empty() && (log.back() == '\0' || log.back() == '\n')) log.pop_back();
  return log;
}

std::string program_log(GLuint program) {
  GLint length = 0;
  glGetProgramiv(program, GL_INFO_LOG_LENGTH, &length);
  std::string log(static_cast<size_t>(length > 0 ? length : 0), '\0');
  if (length > 0) glGetProgramInfoLog(program, length, nullptr, log.data());
  while (!log.empty() && (log.back() == '\0' || log.back() == '\n')) log.pop_back();
  return log;
}

GLuint compile_stage(GLenum stage, const std::string& source, const GeneratedShader* generated) {
  GLuint shader = glCreateShader(stage);
  const char* text = source.c_str();
  const auto length = static_cast<GLint>(source.size());
  glShaderSource(shader, 1, &text, &length);
  glCompileShader(shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok == GL_TRUE) return shader;
  const std::string log = shader_log(shader);
  glDeleteShader(shader);
  if (generated == nullptr) {
    // The vertex shader is ours: a failure is a driver problem, not the graph's.
    throw GlError("the GL driver rejected the renderer's vertex shader: " + log);
  }
  throw ShaderBuildError(driver_log_diagnostics(log, *generated), log);
}

}  // namespace

int uniform_components(GLenum type) {
  switch (type) {
    case GL_FLOAT:
    case GL_INT:
    case GL_BOOL:
    case GL_UNSIGNED_INT: return 1;
    case GL_FLOAT_VEC2:
    case GL_INT_VEC2:
    case GL_BOOL_VEC2: return 2;
    case GL_FLOAT_VEC3:
    case GL_INT_VEC3:
    case GL_BOOL_VEC3: return 3;
    case GL_FLOAT_VEC4:
    case GL_INT_VEC4:
    case GL_BOOL_VEC4: return 4;
    default: return 0;
  }
}

std::vector<Diagnostic> driver_log_diagnostics(std::string_view log, const GeneratedShader& shader) {
  static const std::regex mesa(R"(^\s*\d+:(\d+)\(\d+\):\s*(?:error|warning):\s*(.*)$)");
  static const std::regex nvidia(R"(^\s*\d+\((\d+)\)\s*:\s*(?:error|warning)\s*\w*:\s*(.*)$)");
  static const std::regex amd(R"(^\s*(?:ERROR|WARNING):\s*\d+:(\d+):\s*(.*)$)");
  std::vector<Diagnostic> out;
  size_t start = 0;
  while (start < log.size() && out.size() < kMaxDiagnostics) {
    size_t end = log.find('\n', start);
    if (end == std::string_view::npos) end = log.size();
    const std::string line(log.substr(start, end - start));
    start = end + 1;
    // Only errors: warnings would bury the cause.
    if (line.find("error") == std::string::npos && line.find("ERROR") == std::string::npos) continue;
    std::smatch m;
    Diagnostic d;
    if (std::regex_match(line, m, mesa) || std::regex_match(line, m, nvidia) || std::regex_match(line, m, amd)) {
      // Same wording as glslang's errors in `fxplorer check`: node, node file line, generated line.
      const int generated_line = std::stoi(m[1].str());
      d = shader_error_diagnostic(shader, generated_line, "GL driver: " + m[2].str(), "");
      if (d.node_id.empty()) d.node_id = shader.node_at_line(generated_line);
    } else {
      d.message = "GL driver: " + line;
      d.kind = DiagnosticKind::Shader;
    }
    out.push_back(std::move(d));
  }
  if (out.empty()) {
    Diagnostic d;
    d.message = log.empty() ? "GL driver rejected the shader without a message" : "GL driver: " + std::string(log);
    d.kind = DiagnosticKind::Shader;
    out.push_back(std::move(d));
  }
  return out;
}

GLuint link_full_screen_program(const GeneratedShader& shader) {
  // A code node's body is a shared graph's own text: glslang checks it before the driver sees it,
  // whoever builds the program (render, thumbnails, mesh, the viewer), since a driver given an
  // array of 1e8 floats spends minutes on it (validate_glsl refuses it at its body line). Graphs
  // without a code node skip this: their code is the library's.
  if (std::any_of(shader.line_origins.begin(), shader.line_origins.end(),
                  [](const GeneratedShader::LineOrigin& o) { return o.code_body; })) {
    const ValidationResult checked = validate_generated(shader);
    if (!checked.ok) throw ShaderBuildError(shader_error_diagnostics(shader, checked, "", ""), checked.log);
  }
  const GLuint vertex = compile_stage(GL_VERTEX_SHADER, kFullScreenVertexShader, nullptr);
  GLuint fragment = 0;
  try {
    fragment = compile_stage(GL_FRAGMENT_SHADER, shader.source, &shader);
  } catch (...) {
    glDeleteShader(vertex);
    throw;
  }
  const GLuint id = glCreateProgram();
  glAttachShader(id, vertex);
  glAttachShader(id, fragment);
  glLinkProgram(id);
  glDetachShader(id, vertex);
  glDetachShader(id, fragment);
  glDeleteShader(vertex);
  glDeleteShader(fragment);
  GLint linked = GL_FALSE;
  glGetProgramiv(id, GL_LINK_STATUS, &linked);
  if (linked != GL_TRUE) {
    const std::string log = program_log(id);
    glDeleteProgram(id);
    throw ShaderBuildError(driver_log_diagnostics(log, shader), log);
  }
  return id;
}

std::map<std::string, UniformInfo, std::less<>> active_uniforms(GLuint program) {
  std::map<std::string, UniformInfo, std::less<>> uniforms;
  GLint count = 0, max_name = 0;
  glGetProgramiv(program, GL_ACTIVE_UNIFORMS, &count);
  glGetProgramiv(program, GL_ACTIVE_UNIFORM_MAX_LENGTH, &max_name);
  std::string name(static_cast<size_t>(max_name > 0 ? max_name : 1), '\0');
  for (GLint i = 0; i < count; ++i) {
    GLsizei length = 0;
    GLint size = 0;
    GLenum type = 0;
    glGetActiveUniform(program, static_cast<GLuint>(i), max_name, &length, &size, &type, name.data());
    std::string uniform_name(name.data(), static_cast<size_t>(length));
    const GLint location = glGetUniformLocation(program, uniform_name.c_str());
    if (location >= 0) uniforms[uniform_name] = UniformInfo{location, type};
  }
  return uniforms;
}

void write_uniform(GLuint program, const UniformInfo& info, std::string_view name, const std::vector<double>& value) {
  const int components = uniform_components(info.type);
  if (components == 0 || static_cast<int>(value.size()) != components) {
    throw std::invalid_argument("parameter " + std::string(name) + " takes " + std::to_string(components) +
                                " component(s), got " + std::to_string(value.size()));
  }
  const bool is_float =
      info.type == GL_FLOAT || info.type == GL_FLOAT_VEC2 || info.type == GL_FLOAT_VEC3 || info.type == GL_FLOAT_VEC4;
  if (is_float) {
    float v[4] = {0, 0, 0, 0};
    for (int i = 0; i < components; ++i) v[i] = static_cast<float>(value[static_cast<size_t>(i)]);
    switch (components) {
      case 1: glProgramUniform1fv(program, info.location, 1, v); break;
      case 2: glProgramUniform2fv(program, info.location, 1, v); break;
      case 3: glProgramUniform3fv(program, info.location, 1, v); break;
      default: glProgramUniform4fv(program, info.location, 1, v); break;
    }
  } else {
    // int, enum index and bool uniforms are all set through the integer entry points.
    GLint v[4] = {0, 0, 0, 0};
    for (int i = 0; i < components; ++i) v[i] = static_cast<GLint>(std::lround(value[static_cast<size_t>(i)]));
    switch (components) {
      case 1: glProgramUniform1iv(program, info.location, 1, v); break;
      case 2: glProgramUniform2iv(program, info.location, 1, v); break;
      case 3: glProgramUniform3iv(program, info.location, 1, v); break;
      default: glProgramUniform4iv(program, info.location, 1, v); break;
    }
  }
}

Program::Program(const GeneratedShader& shader) : source_(shader.source) {
  id_ = link_full_screen_program(shader);

  uniforms_ = active_uniforms(id_);
  const auto location_of = [&](std::string_view n) {
    const UniformInfo* u = find_uniform(n);
    return u != nullptr ? u->location : -1;
  };
  resolution = location_of("fx_resolution");
  offset = location_of("fx_offset");
  time = location_of("fx_time");
  frame = location_of("fx_frame");
  mode = location_of("fx_mode");
  accum = location_of("fx_accum");
  // The display program (Target::Display) only resolves: it has no modes.
  if (accum < 0 || (mode < 0 && shader.target != Target::Display)) {
    glDeleteProgram(id_);
    id_ = 0;
    Diagnostic d;
    d.message =
        "the shader does not follow the renderer contract: it never reads fx_mode and fx_accum "
        "(mode 1 must resolve texelFetch(fx_accum, ...))";
    d.kind = DiagnosticKind::Shader;
    throw ShaderBuildError({d}, "");
  }
  guard_nodes_ = shader.loop_guards;
  const bool records = glGetProgramResourceIndex(id_, GL_SHADER_STORAGE_BLOCK, "FxLoopGuards") != GL_INVALID_INDEX;
  if (records && !guard_nodes_.empty()) {
    // One word per guarded code node, zero until its guard fires (emit.cpp, loop_guard_piece).
    const std::vector<GLuint> zeros(guard_nodes_.size(), 0u);
    glCreateBuffers(1, &guard_buffer_);
    glNamedBufferData(guard_buffer_, static_cast<GLsizeiptr>(zeros.size() * sizeof(GLuint)), zeros.data(),
                      GL_DYNAMIC_READ);
  }
}

Program::~Program() {
  if (id_ != 0) glDeleteProgram(id_);
  if (guard_buffer_ != 0) glDeleteBuffers(1, &guard_buffer_);
}

void Program::bind_loop_guards() const {
  if (guard_buffer_ != 0) glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kLoopGuardBinding, guard_buffer_);
}

std::vector<LoopGuardHit> Program::loop_guard_hits() const {
  std::vector<LoopGuardHit> hits;
  if (guard_buffer_ == 0) return hits;
  std::vector<GLuint> words(guard_nodes_.size(), 0u);
  // Waits for the draws that write it: only programs of graphs whose code nodes loop pay this.
  glGetNamedBufferSubData(guard_buffer_, 0, static_cast<GLsizeiptr>(words.size() * sizeof(GLuint)), words.data());
  for (size_t k = 0; k < words.size(); ++k) {
    if (words[k] & 1u) hits.push_back({guard_nodes_[k], false});
    if (words[k] & 2u) hits.push_back({guard_nodes_[k], true});
  }
  return hits;
}

void Program::clear_loop_guards() {
  if (guard_buffer_ != 0) glClearNamedBufferData(guard_buffer_, GL_R32UI, GL_RED_INTEGER, GL_UNSIGNED_INT, nullptr);
}

const UniformInfo* Program::find_uniform(std::string_view name) const {
  auto it = uniforms_.find(name);
  return it != uniforms_.end() ? &it->second : nullptr;
}

Program& ProgramCache::get(const GeneratedShader& shader) {
  auto it = programs_.find(shader.hash);
  // Comparing the source guards against a hash collision (and a hand-made shader with no hash);
  // uniforms' defaults aside, as the hash: use() sets every uniform from the shader's table.
  if (it != programs_.end() && same_program(it->second.program->source(), shader.source)) {
    it->second.used = ++use_clock_;
    return *it->second.program;
  }
  auto program = std::make_unique<Program>(shader);
  ++compiled_;
  return put(shader, std::move(program));
}

Program& ProgramCache::put(const GeneratedShader& shader, std::unique_ptr<Program> program) {
  Entry& entry = programs_[shader.hash];
  entry.program = std::move(program);
  entry.used = ++use_clock_;
  return *entry.program;
}

void ProgramCache::trim(size_t most, const Program* keep) {
  while (programs_.size() > most) {
    auto oldest = programs_.end();
    for (auto it = programs_.begin(); it != programs_.end(); ++it)
      if (it->second.program.get() != keep && it->first != pinned_ &&
          (oldest == programs_.end() || it->second.used < oldest->second.used))
        oldest = it;
    if (oldest == programs_.end()) return;
    programs_.erase(oldest);
  }
}

void ProgramCache::abandon_all() {
  for (auto& entry : programs_) entry.second.program->abandon();
  programs_.clear();
}

}  // namespace fx::gl
