// SPDX-License-Identifier: MIT
// The WebGL rules glslang does not apply (engine/src/glsl/webgl_rules.h): each shader here was
// compiled in Debian's Chromium (WebGL2 through ANGLE) when the rule was written, and the edges
// are the ones measured there: ANGLE refused exactly the shaders these tests expect refused. The
// ES dialects (the page's and Shadertoy's) apply them; desktop GLSL does not.
#include <gtest/gtest.h>

#include <string>

#include "fx/codegen.h"
#include "fx/glsl_validator.h"
#include "fx/graph_io.h"
#include "fx/node_library.h"

namespace {

const std::string kHeader = "#version 300 es\nprecision highp float;\nprecision highp int;\nout vec4 o;\n";

fx::ValidationResult es(const std::string& body) { return fx::validate_glsl(kHeader + body, fx::GlslDialect::Es300); }

std::string messages(const fx::ValidationResult& r) {
  std::string out;
  for (const auto& e : r.errors) out += std::to_string(e.line) + ": " + e.message + "\n";
  return out;
}

bool refused_with(const fx::ValidationResult& r, const std::string& text) {
  return !r.ok && messages(r).find(text) != std::string::npos;
}

TEST(WebglRules, TernaryOnAStructOrArrayIsRefusedAtItsLineAndIfElseIsNot) {
  // ANGLE: "'?:' : ternary operator is not allowed for structures" (the three example pages).
  const std::string ternary =
      "struct Sdf { float d; };\nuniform float u;\nSdf pick(Sdf a, Sdf b) {\n  return a.d < b.d ? a : b;\n}\n"
      "void main() { o = vec4(pick(Sdf(u), Sdf(1.0)).d); }\n";
  const fx::ValidationResult r = es(ternary);
  ASSERT_TRUE(refused_with(r, "'?:' on a structure (Sdf)")) << messages(r);
  EXPECT_EQ(r.errors[0].line, 5 + 3) << "the ?: line, after the 4 header lines";
  const std::string rewritten =
      "struct Sdf { float d; };\nuniform float u;\nSdf pick(Sdf a, Sdf b) {\n  if (a.d < b.d) return a;\n"
      "  return b;\n}\nvoid main() { o = vec4(pick(Sdf(u), Sdf(1.0)).d); }\n";
  EXPECT_TRUE(es(rewritten).ok) << messages(es(rewritten));
  // Desktop GLSL (the native renderer) has no such rule.
  EXPECT_TRUE(fx::validate_glsl("#version 450 core\nout vec4 o;\n" + ternary, fx::GlslDialect::Desktop450).ok);
  // A scalar ?: is fine; an array one is not.
  EXPECT_TRUE(es("uniform float u;\nvoid main() { o = vec4(u < 0.5 ? 1.0 : 2.0); }\n").ok);
  EXPECT_TRUE(
      refused_with(es("uniform float u;\nvoid main() { float a[2] = float[2](1.0, 2.0);\n"
                      "  float b[2] = float[2](3.0, 4.0);\n  float c[2] = u < 0.5 ? a : b; o = vec4(c[0]); }\n"),
                   "'?:' on an array"));
  // Shadertoy runs in WebGL too: the same rule, at the body's own line.
  const fx::ValidationResult toy = fx::validate_glsl(
      "struct Sdf { float d; };\nSdf pick(Sdf a, Sdf b) { return a.d < b.d ? a : b; }\n"
      "void mainImage(out vec4 c, in vec2 f) { c = vec4(pick(Sdf(iTime), Sdf(1.0)).d); }\n",
      fx::GlslDialect::ShadertoyEs300);
  ASSERT_TRUE(refused_with(toy, "'?:' on a structure")) << messages(toy);
  EXPECT_EQ(toy.errors[0].line, 2);
}

TEST(WebglRules, NamesWebglReservesAreRefused) {
  EXPECT_TRUE(refused_with(es("void main() { float webgl_x = 1.0; o = vec4(webgl_x); }\n"), "'webgl_x'"));
  EXPECT_TRUE(refused_with(es("void main() { float _webgl_x = 1.0; o = vec4(_webgl_x); }\n"), "'_webgl_x'"));
  EXPECT_TRUE(refused_with(es("struct S { float webgl_d; };\nvoid main() { S s = S(1.0); o = vec4(s.webgl_d); }\n"),
                           "'webgl_d'"));
  EXPECT_TRUE(refused_with(es("float webgl_f() { return 1.0; }\nvoid main() { o = vec4(webgl_f()); }\n"), "'webgl_f'"));
  // "__" is reserved: glslang warns, ANGLE refuses (a macro name with "__" passes both).
  EXPECT_TRUE(refused_with(es("void main() { float a__b = 1.0; o = vec4(a__b); }\n"), "'a__b'"));
  EXPECT_TRUE(refused_with(es("float f__g() { return 1.0; }\nvoid main() { o = vec4(f__g()); }\n"), "'f__g'"));
  EXPECT_TRUE(es("#define A__B 1.0\nvoid main() { o = vec4(A__B); }\n").ok);
  EXPECT_TRUE(es("void main() { float webglx = 1.0, a_b = 2.0; o = vec4(webglx + a_b); }\n").ok);
}

std::string call_chain(int functions) {
  std::string s = "float f0(float x) { return x * 1.001; }\n";
  for (int i = 1; i < functions; ++i)
    s += "float f" + std::to_string(i) + "(float x) { return f" + std::to_string(i - 1) + "(x) + 0.001; }\n";
  return s + "uniform float u;\nvoid main() { o = vec4(f" + std::to_string(functions - 1) + "(u)); }\n";
}

TEST(WebglRules, CallsNestAtMost256DeepMainIncluded) {
  // Chromium: 255 functions below main compile, 256 fail ("Call stack too deep (larger than 256)").
  EXPECT_TRUE(es(call_chain(255)).ok) << messages(es(call_chain(255)));
  const fx::ValidationResult deep = es(call_chain(256));
  ASSERT_TRUE(refused_with(deep, "calls nest 257 functions deep (main -> f255 -> f254 -> ...")) << messages(deep);
  // Reported at the function past the limit (f0 here): in a shader of nodes, the node that made it.
  EXPECT_EQ(deep.errors[0].line, 5);
}

std::string nested_sum(int levels) {
  std::string e = "u";
  for (int i = 0; i < levels; ++i) e = "(" + e + " + u * " + std::to_string(i) + ".0)";
  return "uniform float u;\nvoid main() { o = vec4(" + e + "); }\n";
}

std::string nested_ifs(int levels) {
  std::string s = "o = vec4(0.0);";
  for (int i = 0; i < levels; ++i) s = "if (u > " + std::to_string(i) + ".0) { " + s + " }";
  return "uniform float u;\nvoid main() { o = vec4(1.0); " + s + " }\n";
}

TEST(WebglRules, TreesAsDeepAsAngleRefusesAreRefused) {
  // Chromium's edges ("Expression too complex."): a sum nested 250 deep compiles, 251 does not;
  // ifs nested 126 deep compile, 127 do not.
  EXPECT_TRUE(es(nested_sum(250)).ok) << messages(es(nested_sum(250)));
  EXPECT_TRUE(refused_with(es(nested_sum(251)), "nest 257 deep: WebGL refuses more than 256"))
      << messages(es(nested_sum(251)));
  EXPECT_TRUE(es(nested_ifs(126)).ok) << messages(es(nested_ifs(126)));
  EXPECT_TRUE(refused_with(es(nested_ifs(127)), "Expression too complex"));
}

TEST(WebglRules, AtMost255Parameters) {
  auto with_params = [](int n) {
    std::string params, args;
    for (int i = 0; i < n; ++i) {
      params += std::string(i ? ", " : "") + "float a" + std::to_string(i);
      args += std::string(i ? ", " : "") + "1.0";
    }
    return "float f(" + params + ") { return a0; }\nvoid main() { o = vec4(f(" + args + ")); }\n";
  };
  EXPECT_TRUE(es(with_params(255)).ok);
  EXPECT_TRUE(refused_with(es(with_params(256)), "'f' has 256 parameters"));
}

// The combine nodes chose between two Sdf values with ?: (three example pages showed only ANGLE's
// error); each of them in a graph now validates for both browser targets.
TEST(WebglRules, EveryCombineNodeValidatesForThePageAndShadertoy) {
  const fx::NodeLibrary& library = fx::NodeLibrary::builtin();
  for (const std::string type : {"union", "intersection", "subtraction", "half_space_cut"}) {
    const bool two = type != "half_space_cut";
    const std::string text = R"({"format": "fxplorer-graph", "version": 1, "nodes": [
      {"id": "a", "type": "sphere"}, {"id": "b", "type": "box"}, {"id": "c", "type": ")" +
                             type + R"("}, {"id": "render", "type": "render"}], "links": [)" +
                             (two ? R"({"from": "a.out", "to": "c.a"}, {"from": "b.out", "to": "c.b"})"
                                  : R"({"from": "a.out", "to": "c.in"})") +
                             R"(, {"from": "c.out", "to": "render.scene"}]})";
    const fx::Graph g = fx::parse_graph(text, "g.json", library);
    for (fx::Target target : {fx::Target::Web, fx::Target::Shadertoy}) {
      const fx::GeneratedShader s = fx::generate_shader(g, library, {target, false});
      const fx::ValidationResult r = fx::validate_generated(s);
      EXPECT_TRUE(r.ok) << type << " " << fx::target_info(target).name << ":\n" << messages(r);
    }
  }
}

}  // namespace
