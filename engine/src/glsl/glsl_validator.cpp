// SPDX-License-Identifier: MIT
// In-process GLSL validation with glslang's C++ API. glslang's built-in symbol tables cost
// ~100 ms to set up on first use, so the process initialises once and reuses them.
#include "fx/glsl_validator.h"

#include <glslang/MachineIndependent/localintermediate.h>
#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <limits>
#include <map>
#include <mutex>
#include <regex>
#include <sstream>

#include "fx/code_node.h"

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

long long saturating_product(long long a, long long b) {
  return a > std::numeric_limits<long long>::max() / b ? std::numeric_limits<long long>::max() : a * b;
}

// The elements a variable of `type` holds: its dimensions multiplied (an unsized one counts 1),
// a struct's members summed (their own arrays included).
long long elements_of(const glslang::TType& type) {
  long long n = 1;
  if (const glslang::TArraySizes* sizes = type.getArraySizes())
    for (int d = 0; d < sizes->getNumDims(); ++d) n = saturating_product(n, std::max(1, sizes->getDimSize(d)));
  if (type.isStruct()) {
    long long members = 0;
    for (const glslang::TTypeLoc& member : *type.getStruct())
      members = std::min(std::numeric_limits<long long>::max() / 2, members + elements_of(*member.type));
    n = saturating_product(n, std::max(1ll, members));
  }
  return n;
}

// Every variable of the parsed shader holding more than kMaxCodeArrayElements, once each, at the
// first line the tree mentions it (its declaration when initialised, else its first use; the
// linker objects carry every global). The driver would have to compile such an array: Mesa spent
// over a minute and 3.9 GB on float[100000000]. A walk with its own stack: a deep expression
// cannot overflow ours. (Debian's glslang has no RTTI, so no TIntermTraverser subclass.)
void collect_large_arrays(TIntermNode* root, int line_offset, ValidationResult& result) {
  std::vector<TIntermNode*> stack{root};
  std::map<long long, std::pair<int, std::string>> found;  // symbol id -> line, message
  while (!stack.empty()) {
    TIntermNode* node = stack.back();
    stack.pop_back();
    if (node == nullptr) continue;
    if (glslang::TIntermSymbol* symbol = node->getAsSymbolNode()) {
      const long long elements = elements_of(symbol->getType());
      if (elements > kMaxCodeArrayElements) {
        const int line = symbol->getLoc().line - line_offset;
        auto [it, added] = found.try_emplace(symbol->getId(), line, "");
        if (added || line < it->second.first) {
          it->second.first = line;
          it->second.second = "'" + std::string(symbol->getName().c_str()) + "' holds " + std::to_string(elements) +
                              " elements; an array in a shader holds at most " + std::to_string(kMaxCodeArrayElements);
        }
      }
    } else if (glslang::TIntermAggregate* aggregate = node->getAsAggregate()) {
      for (TIntermNode* child : aggregate->getSequence()) stack.push_back(child);
    } else if (glslang::TIntermBinary* binary = node->getAsBinaryNode()) {
      stack.push_back(binary->getLeft());
      stack.push_back(binary->getRight());
    } else if (glslang::TIntermUnary* unary = node->getAsUnaryNode()) {
      stack.push_back(unary->getOperand());
    } else if (glslang::TIntermSelection* selection = node->getAsSelectionNode()) {
      stack.push_back(selection->getCondition());
      stack.push_back(selection->getTrueBlock());
      stack.push_back(selection->getFalseBlock());
    } else if (glslang::TIntermLoop* loop = node->getAsLoopNode()) {
      stack.push_back(loop->getBody());
      stack.push_back(loop->getTest());
      stack.push_back(loop->getTerminal());
    } else if (glslang::TIntermBranch* branch = node->getAsBranchNode()) {
      stack.push_back(branch->getExpression());
    } else if (glslang::TIntermSwitch* branch_table = node->getAsSwitchNode()) {
      stack.push_back(branch_table->getCondition());
      stack.push_back(branch_table->getBody());
    }
  }
  std::vector<std::pair<int, std::string>> errors;
  for (auto& [id, error] : found) errors.push_back(std::move(error));
  std::sort(errors.begin(), errors.end());
  for (auto& [line, message] : errors) result.errors.push_back({line, "", message});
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
  if (parsed) collect_large_arrays(shader.getIntermediate()->getTreeRoot(), line_offset, result);
  if (parsed && result.errors.empty()) {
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

namespace {

// The code body line that declares what an error elsewhere names: text that closes a body's
// function early can declare a second `main` (or any name the generator declares), and glslang
// reports the clash at the generator's declaration, after the body's (the entry point, the output
// node's code). The first code body line
// where the error's quoted name stands as a word, or 0.
int code_line_naming(const GeneratedShader& shader, const std::string& message) {
  const size_t open = message.find('\'');
  const size_t close = open == std::string::npos ? open : message.find('\'', open + 1);
  if (close == std::string::npos || close == open + 1) return 0;
  const std::string name = message.substr(open + 1, close - open - 1);
  const auto word = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; };
  if (!std::all_of(name.begin(), name.end(), word)) return 0;
  size_t start = 0;
  for (size_t k = 0; k < shader.line_origins.size() && start < shader.source.size(); ++k) {
    size_t end = shader.source.find('\n', start);
    if (end == std::string::npos) end = shader.source.size();
    if (shader.line_origins[k].code_body && shader.line_origins[k].line > 0) {
      const std::string_view text(shader.source.data() + start, end - start);
      for (size_t at = text.find(name); at != std::string_view::npos; at = text.find(name, at + 1))
        if ((at == 0 || !word(text[at - 1])) && (at + name.size() == text.size() || !word(text[at + name.size()])))
          return static_cast<int>(k) + 1;
    }
    start = end + 1;
  }
  return 0;
}

}  // namespace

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
  for (auto& e : result.errors) {
    // An error outside the code bodies that names what a body declares is that body's clash.
    const GeneratedShader::LineOrigin* origin = shader.origin_of_line(e.line);
    if (!(origin && origin->code_body))
      if (const int body_line = code_line_naming(shader, e.message); body_line > 0) e.line = body_line;
    e.node_id = shader.node_at_line(e.line);
  }
  return result;
}

ValidationResult validate_generated(const GeneratedShader& shader) {
  return validate_generated(shader, target_info(shader.target).dialect);
}

}  // namespace fx
