// SPDX-License-Identifier: MIT
#pragma once
// A linked GL program built from a generated fragment shader plus the renderer's full-screen
// triangle vertex shader, with its active uniforms looked up once.
#include <epoxy/gl.h>

#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "fx/codegen.h"
#include "fx/diagnostics.h"

namespace fx::gl {

// The full-screen triangle: three vertices from gl_VertexID cover the viewport, no buffers.
// Every fragment program of the engine (renderer, field sampler) pairs with it.
inline constexpr const char* kFullScreenVertexShader = R"(#version 450 core
void main() {
  vec2 corner = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
  gl_Position = vec4(corner * 2.0 - 1.0, 0.0, 1.0);
}
)";

struct UniformInfo {
  GLint location = -1;
  GLenum type = 0;  // GL_FLOAT, GL_FLOAT_VEC3, GL_INT, GL_BOOL, ...
};

// The active uniforms of a linked program by name (those the driver did not optimise away).
std::map<std::string, UniformInfo, std::less<>> active_uniforms(GLuint program);

// Sets one param uniform of `program` from its components (floats, or ints for int, enum and
// bool uniforms). Throws std::invalid_argument when the count does not fit the uniform's type.
void write_uniform(GLuint program, const UniformInfo& info, std::string_view name, const std::vector<double>& value);

// Compiles the full-screen vertex shader and `shader`'s fragment code and links them; returns
// the program id (the caller owns it). Throws ShaderBuildError naming the failing lines' nodes.
GLuint link_full_screen_program(const GeneratedShader& shader);

class Program {
 public:
  // Compiles and links; throws ShaderBuildError naming the nodes of the failing lines.
  explicit Program(const GeneratedShader& shader);
  ~Program();
  Program(const Program&) = delete;
  Program& operator=(const Program&) = delete;

  GLuint id() const { return id_; }
  // Forgets the program without deleting it: its context is gone (see Renderer::set_context_reset).
  void abandon() {
    id_ = 0;
    guard_buffer_ = 0;
  }
  const std::string& source() const { return source_; }
  // The active uniform called `name`, nullptr when absent or optimised away.
  const UniformInfo* find_uniform(std::string_view name) const;

  // The flags of its code nodes' loop guards (GeneratedShader::loop_guards), a buffer of its own
  // so that a flag always names a node of this program: bound at kLoopGuardBinding before its
  // draws; read back (a wait for the GPU); zeroed. Nothing where no guard records.
  void bind_loop_guards() const;
  std::vector<LoopGuardHit> loop_guard_hits() const;
  void clear_loop_guards();

  // The renderer contract's uniforms (-1 where the shader does not use one).
  GLint resolution = -1, offset = -1, time = -1, frame = -1, mode = -1, accum = -1;

 private:
  GLuint id_ = 0;
  GLuint guard_buffer_ = 0;
  std::vector<std::string> guard_nodes_;
  std::string source_;
  std::map<std::string, UniformInfo, std::less<>> uniforms_;
};

// Components a uniform of GL type `type` takes, 0 for types parameters never have.
int uniform_components(GLenum type);

// Programs keyed by GeneratedShader::hash, so hot reload and re-renders never recompile an
// unchanged shader.
class ProgramCache {
 public:
  Program& get(const GeneratedShader& shader);
  // A program linked elsewhere (another context sharing objects, see fx::PreparedProgram).
  Program& put(const GeneratedShader& shader, std::unique_ptr<Program> program);
  // Deletes the least recently used programs but `keep` until at most `most` are left: baked
  // variants (one per set of param values) must not pile up.
  void trim(size_t most, const Program* keep);
  // A program trim never deletes while it is cached (the viewer's uniform program, which every
  // edit may need at once).
  void pin(std::uint64_t hash) { pinned_ = hash; }
  size_t size() const { return programs_.size(); }
  bool contains(std::uint64_t hash) const { return programs_.count(hash) > 0; }
  long long compiled() const { return compiled_; }  // programs get() compiled (put's not counted)
  void clear() { programs_.clear(); }
  void abandon_all();  // after a lost context: forget every program without deleting it

 private:
  struct Entry {
    std::unique_ptr<Program> program;
    std::uint64_t used = 0;  // use_clock_ when last got
  };
  std::unordered_map<std::uint64_t, Entry> programs_;
  std::uint64_t use_clock_ = 0;
  std::uint64_t pinned_ = 0;
  long long compiled_ = 0;
};

// Turns a driver's info log into diagnostics on generated lines and their nodes. Understands
// Mesa ("0:12(5): error: ..."), NVIDIA ("0(12) : error C1008: ...") and AMD/glslang
// ("ERROR: 0:12: ...") formats; lines it cannot place become diagnostics with line 0.
std::vector<Diagnostic> driver_log_diagnostics(std::string_view log, const GeneratedShader& shader);

}  // namespace fx::gl
