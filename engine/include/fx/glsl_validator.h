// SPDX-License-Identifier: MIT
#pragma once
// In-process GLSL validation with glslang (parse + link), errors mapped back to nodes.
#include <string>
#include <vector>

#include "fx/codegen.h"
#include "fx/diagnostics.h"

namespace fx {

struct ShaderMessage {
  int line = 0;         // 1-based line in the source given (not the wrapper)
  std::string node_id;  // the node that produced that line, "" if none
  std::string message;  // glslang's text without its "ERROR: 0:line:" prefix
};

struct ValidationResult {
  bool ok = false;
  std::vector<ShaderMessage> errors;
  std::string log;  // glslang's full info log
};

ValidationResult validate_glsl(const std::string& source, GlslDialect dialect);
// Validates generated code and names the producing node on each error.
ValidationResult validate_generated(const GeneratedShader& shader, GlslDialect dialect);
// The same in the dialect of the target the shader was generated for (fx/codegen_targets.h).
ValidationResult validate_generated(const GeneratedShader& shader);

// A shader error on generated line `line` as a Diagnostic naming the node, its type and the node
// file line that produced it. Used for glslang's errors and for the GL driver's.
Diagnostic shader_error_diagnostic(const GeneratedShader& shader, int line, const std::string& message,
                                   const std::string& graph_file);
// Every error of a validation that way (kind Shader), each message after `tag` (e.g. "[shadertoy] "):
// the one conversion the commands and the viewer use.
std::vector<Diagnostic> shader_error_diagnostics(const GeneratedShader& shader, const ValidationResult& result,
                                                 const std::string& graph_file, const std::string& tag = "");

// The Shadertoy wrapper placed around a mainImage body (shared with the test host).
std::string wrap_shadertoy(const std::string& body);
int shadertoy_wrapper_lines();  // lines the wrapper adds before the body

}  // namespace fx
