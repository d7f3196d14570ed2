// In-process GLSL validation with glslang's C++ API. glslang's built-in symbol tables cost
// ~100 ms to set up on first use, so the process initialises once and reuses them.
#include "fx/glsl_validator.h"

#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>

#include <cstdlib>
#include <mutex>
#include <regex>
#include <sstream>

#include "validation_cache.h"
#include "webgl_rules.h"

namespace fx {

namespace {

void initialise_glslang_once() {
  static std::once_flag once;
  std::call_once(once, [] {
    glslang::InitializeProcess();
    std::atexit([] { glslang::FinalizeProcess(); });
  });
}

// Shadertoy compiles a mainImage body as WebGL2 GLSL ES 3.00 inside this kind of wrapper.
const char* const kShadertoyPrefix =
    "#version 300 es\n"
    "precision highp float;\n"
    "precision highp int;\n"
    "uniform vec3 iResolution;\n"
    "uniform float iTime;\n"
    "uniform float iTimeDelta;\n"
    "uniform int iFrame;\n"
    "uniform vec4 iMouse;\n"
    "uniform vec4 iDate;\n"
    "out vec4 fx_shadertoy_color;\n";
const char* const kShadertoySuffix = "\nvoid main() { mainImage(fx_shadertoy_color, gl_FragCoord.xy); }\n";

// glslang reports "ERROR: 0:LINE: message"; the line is in the string given to it.
void collect_errors(const std::string& log, int line_offset, ValidationResult& result) {
  static const std::regex kError(R"(^ERROR: (?:\d+|\w+):(\d+): (.*)$)");
  std::istringstream lines(log);
  std::string line;
  while (std::getline(lines, line)) {
    std::smatch m;
    if (std::regex_match(line, m, kError)) {
      result.errors.push_back({std::stoi(m[1]) - line_offset, "", m[2]});
    } else if (line.starts_with("ERROR: ") && line.find("compilation errors") == std::string::npos) {
      result.errors.push_back({0, "", line.substr(7)});
    }
  }
}

}  // namespace

std::string wrap_shadertoy(const std::string& body) { return kShadertoyPrefix + body + kShadertoySuffix; }

int shadertoy_wrapper_lines() {
  int n = 0;
  for (const char* c = kShadertoyPrefix; *c; ++c) n += *c == '\n';
  return n;
}

ValidationResult validate_glsl(const std::string& source, GlslDialect dialect) {
  const bool shadertoy = dialect == GlslDialect::ShadertoyEs300;
  const bool es = shadertoy || dialect == GlslDialect::Es300;
  const std::string text = shadertoy ? wrap_shadertoy(source) : source;
  // A shader this user's glslang accepted before is not parsed again (validation_cache.h).
  // "+webgl": the ES records are checked against ANGLE's rules too (webgl_rules.h), so a record
  // from before those rules does not let a shader WebGL refuses pass.
  const auto record = validation_cache::entry_for(shadertoy ? "shadertoy-es300+webgl"
                                                  : es      ? "es300+webgl"
                                                            : "desktop-450",
                                                  text);
  if (record && validation_cache::known_valid(*record)) return ValidationResult{true, {}, ""};
  initialise_glslang_once();
  const int line_offset = shadertoy ? shadertoy_wrapper_lines() : 0;

  glslang::TShader shader(EShLangFragment);
  const char* strings[] = {text.c_str()};
  shader.setStrings(strings, 1);
  // Plain GLSL checking: EShClientOpenGL would demand explicit locations on every uniform.
  shader.setEnvInput(glslang::EShSourceGlsl, EShLangFragment, glslang::EShClientNone, 100);
  shader.setEnvClient(glslang::EShClientNone, static_cast<glslang::EShTargetClientVersion>(0));
  shader.setEnvTarget(glslang::EShTargetNone, static_cast<glslang::EShTargetLanguageVersion>(0));
  const auto messages = static_cast<EShMessages>(EShMsgDefault | EShMsgCascadingErrors);

  ValidationResult result;
  bool parsed = shader.parse(GetDefaultResources(), es ? 300 : 450, false, messages);
  result.log = shader.getInfoLog();
  if (parsed) {
    // Linking catches what one stage cannot: a missing main, unresolved prototypes.
    glslang::TProgram program;
    program.addShader(&shader);
    if (!program.link(messages)) {
      result.log += program.getInfoLog();
      collect_errors(program.getInfoLog(), 0, result);
      if (result.errors.empty()) result.errors.push_back({0, "", "link failed"});
    }
    // Both ES dialects run in a browser (the page and Shadertoy): ANGLE's rules as well.
    if (es && result.errors.empty())
      for (ShaderMessage& m : webgl_rules::check(shader, result.log, line_offset))
        result.errors.push_back(std::move(m));
  } else {
    collect_errors(result.log, line_offset, result);
    if (result.errors.empty()) result.errors.push_back({0, "", "parse failed"});
  }
  result.ok = result.errors.empty();
  if (result.ok && record) validation_cache::remember_valid(*record);
  return result;
}

Diagnostic shader_error_diagnostic(const GeneratedShader& shader, int line, const std::string& message,
                                   const std::string& graph_file) {
  Diagnostic d;
  d.file = graph_file;
  const GeneratedShader::LineOrigin* origin = shader.origin_of_line(line);
  std::string where = "generated line " + std::to_string(line);
  if (origin && origin->code_body) {
    // A code node's body is the user's text: its own line, not the generated one.
    d.node_id = origin->node_id;
    std::string text = message;
    while (!text.empty() && text.back() == ' ') text.pop_back();  // glslang ends some with a space
    d.message = "(code) " + (origin->line > 0 ? "body line " + std::to_string(origin->line) : std::string("body")) +
                ": " + text;
    d.kind = DiagnosticKind::Shader;
    return d;
  }
  if (origin && !origin->file.empty()) {
    d.node_id = origin->node_id;
    where = origin->file + (origin->line > 0 ? ":" + std::to_string(origin->line) : "") + ", " + where;
  }
  d.message = "GLSL error (" + where + "): " + message;
  d.kind = DiagnosticKind::Shader;
  return d;
}

std::vector<Diagnostic> shader_error_diagnostics(const GeneratedShader& shader, const ValidationResult& result,
                                                 const std::string& graph_file, const std::string& tag) {
  std::vector<Diagnostic> out;
  out.reserve(result.errors.size());
  for (const ShaderMessage& e : result.errors) {
    out.push_back(shader_error_diagnostic(shader, e.line, e.message, graph_file));
    out.back().message.insert(0, tag);
  }
  return out;
}

ValidationResult validate_generated(const GeneratedShader& shader, GlslDialect dialect) {
  ValidationResult result = validate_glsl(shader.source, dialect);
  for (auto& e : result.errors) e.node_id = shader.node_at_line(e.line);
  return result;
}

ValidationResult validate_generated(const GeneratedShader& shader) {
  return validate_generated(shader, target_info(shader.target).dialect);
}

}  // namespace fx
