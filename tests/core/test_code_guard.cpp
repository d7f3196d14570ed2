// SPDX-License-Identifier: MIT
// What a code node's body cannot do to the machine (docs/code-node.md, "What a shared graph's code
// can and cannot do"), in the core: every loop form gets the generator's guard, the body's lines
// stay its own, and preprocessor directives and line continuations are refused at their body
// line. The guards firing in a render, arrays and glslang's errors: tests/test_code_guard.cpp.
#include <gtest/gtest.h>

#include <algorithm>

#include "../code_node_scene.h"
#include "../test_support.h"
#include "fx/code_node.h"
#include "fx/codegen.h"
#include "fx/graph_io.h"

namespace {

using fx::test::kCodeSphere;
using fx::test::replace;
using fx::test::scene;

using fx::test::builtin_library;

const std::string kSphereBody = R"(return Sdf(length(p) - $radius, fx_trap_update(fx_trap_init(), p));\n)";

// The code sphere with `body` (JSON-escaped) instead of its own.
std::string with_body(const std::string& body) { return replace(scene(kCodeSphere), kSphereBody, body); }

size_t count(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// The lines of the generated source that came from the body, in order.
std::vector<std::string> body_lines(const fx::GeneratedShader& shader) {
  std::vector<std::string> lines;
  size_t start = 0;
  for (size_t k = 0; k < shader.line_origins.size(); ++k) {
    const size_t end = shader.source.find('\n', start);
    if (shader.line_origins[k].code_body && shader.line_origins[k].line > 0)
      lines.push_back(shader.source.substr(start, end - start));
    start = end + 1;
  }
  return lines;
}

struct LoopForm {
  const char* name;
  std::string body;  // JSON-escaped
  int loops;
  std::vector<std::string> expected;  // pieces of the guarded body, in the generated source
};

TEST(CodeGuard, EveryLoopFormIsGuardedOnItsOwnLines) {
  const std::string g = "fx_loop_guard(fx_loop_n, 0)";
  const std::string ret = R"(return Sdf(length(p) - 1.0, fx_trap_update(fx_trap_init(), p));\n)";
  const std::vector<LoopForm> forms = {
      {"for(;;)", "for(;;){}\\n" + ret, 1, {"for(; " + g + ";){}"}},
      {"for with a condition",
       "float d = 0.0;\\nfor (int i = 0; i < 10; ++i) d += 0.1;\\n" + ret,
       1,
       {"for (int i = 0; (i < 10) && " + g + "; ++i) d += 0.1;"}},
      {"while(true)", "while (true) {}\\n" + ret, 1, {"while ((true) && " + g + ") {}"}},
      {"do-while",
       "int i = 0;\\ndo { i++; } while (i < 1000000000);\\n" + ret,
       1,
       {"do { i++; } while ((i < 1000000000) && " + g + ");"}},
      {"nested, without braces, continue",
       "float d = 0.0;\\nfor (int i = 0; i < 4; i++)\\n  for (int j = 0; ; j++) {\\n    if (j < 2) continue;\\n    d "
       "+= "
       "1.0;\\n  }\\n" +
           ret,
       2,
       {"for (int i = 0; (i < 4) && " + g + "; i++)", "for (int j = 0; " + g + "; j++) {", "if (j < 2) continue;"}},
      {"a condition over lines, with comments and parentheses",
       "int n = 0;\\nwhile ((n < 3) // still\\n   /* ( */ ) n++;\\n" + ret,
       1,
       {"while (((n < 3) // still", "   /* ( */ ) && " + g + ") n++;"}},
  };
  for (const LoopForm& form : forms) {
    SCOPED_TRACE(form.name);
    const fx::Graph graph = fx::parse_graph(with_body(form.body), "g.json", builtin_library());
    for (fx::Target target : {fx::Target::Glsl, fx::Target::Shadertoy, fx::Target::Web}) {
      const fx::GeneratedShader shader = fx::generate_shader(graph, builtin_library(), {target});
      EXPECT_EQ(shader.loop_guards, std::vector<std::string>{"ball"});
      EXPECT_EQ(count(shader.source, g), static_cast<size_t>(form.loops));
      EXPECT_EQ(count(shader.source, "int fx_loop_n = 0; "), 1u);
      // Only the glsl target's renderer reads flags back; the others just break out.
      EXPECT_EQ(shader.source.find("atomicOr(fx_loop_guard_fired[slot]") != std::string::npos,
                target == fx::Target::Glsl);
      const std::vector<std::string> lines = body_lines(shader);
      const std::string joined = [&] {
        std::string s;
        for (const std::string& l : lines) s += l + "\n";
        return s;
      }();
      for (const std::string& piece : form.expected) EXPECT_NE(joined.find(piece), std::string::npos) << joined;
      // No line added or lost: the guard sits on the loop's own lines (and one more line: the
      // bound's function, nb_ball, is the node's line 1 too).
      EXPECT_EQ(lines.size(), static_cast<size_t>(count(form.body, "\\n")) + 1) << joined;
    }
  }
}

TEST(CodeGuard, WordsAndCommentsThatOnlyLookLikeLoopsAreLeftAlone) {
  const fx::Graph graph = fx::parse_graph(
      with_body(R"(// for (;;) while (true)\n/* do { } while (true); */\nfloat format = 1.0, whiles = 2.0;\n)" +
                kSphereBody),
      "g.json", builtin_library());
  const fx::GeneratedShader shader = fx::generate_shader(graph, builtin_library());
  EXPECT_TRUE(shader.loop_guards.empty());
  EXPECT_EQ(shader.source.find("fx_loop_guard"), std::string::npos);
  // A graph without a loop in a code body pays nothing: no guard function is written.
  const fx::GeneratedShader plain =
      fx::generate_shader(fx::parse_graph(scene(kCodeSphere), "g.json", builtin_library()), builtin_library());
  EXPECT_EQ(plain.source.find("fx_loop_guard"), std::string::npos);
}

TEST(CodeGuard, EachCodeNodeHasItsOwnSlot) {
  // Two code nodes that loop, one inside a union: slots in schedule order, named by node.
  std::string json = with_body(R"(for (int i = 0; i < 3; i++) {}\n)" + kSphereBody);
  json = replace(
      json, R"({"id": "sun")",
      R"({"id": "box", "type": "code", "code": {"output": "sdf", "body": "float d = 0.0;\nwhile (d < 1.0) d += 0.5;\nreturn Sdf(length(p) - d, fx_trap_update(fx_trap_init(), p));\n"}},
  {"id": "both", "type": "union", "params": {}},
  {"id": "sun")");
  json = replace(
      json, R"({"from": "ball.out", "to": "render.scene"})",
      R"({"from": "ball.out", "to": "both.a"}, {"from": "box.out", "to": "both.b"}, {"from": "both.out", "to": "render.scene"})");
  const fx::GeneratedShader shader =
      fx::generate_shader(fx::parse_graph(json, "g.json", builtin_library()), builtin_library());
  ASSERT_EQ(shader.loop_guards.size(), 2u);
  EXPECT_TRUE(std::is_permutation(shader.loop_guards.begin(), shader.loop_guards.end(),
                                  std::vector<std::string>{"ball", "box"}.begin()));
  EXPECT_EQ(count(shader.source, "fx_loop_guard(fx_loop_n, 0)"), 1u);
  EXPECT_EQ(count(shader.source, "fx_loop_guard(fx_loop_n, 1)"), 1u);
}

std::vector<std::string> problems_of(const std::string& json) {
  std::vector<std::string> out;
  try {
    fx::parse_graph(json, "g.json", builtin_library());
  } catch (const fx::InputError& e) {
    for (const fx::Diagnostic& d : e.diagnostics()) out.push_back(d.to_string());
  }
  return out;
}

TEST(CodeGuard, DirectivesAreRefusedAtTheirBodyLine) {
  const std::vector<std::pair<std::string, std::string>> directives = {{"line 1", "line"},
                                                                       {"define return discard;", "define"},
                                                                       {"if 0", "if"},
                                                                       {"ifdef X", "ifdef"},
                                                                       {"undef X", "undef"},
                                                                       {"pragma optimize(off)", "pragma"},
                                                                       {"extension GL_EXT_foo : enable", "extension"},
                                                                       {"version 100", "version"},
                                                                       {"error no", "error"},
                                                                       {"  define X 1", "define"}};
  for (const auto& [directive, name] : directives) {
    SCOPED_TRACE(directive);
    const std::vector<std::string> problems =
        problems_of(with_body(R"(float d = 1.0;\n#)" + directive + R"(\n)" + kSphereBody));
    ASSERT_EQ(problems.size(), 1u);
    EXPECT_EQ(problems[0], "g.json: node 'ball' at /nodes/0/code/body: body line 2: preprocessor directives (#" + name +
                               ") are not allowed in a body: use a const or a function instead");
  }
  // Many: the first, and how many more.
  const std::vector<std::string> many = problems_of(with_body(R"(#if 1\n#endif\n#if 2\n)" + kSphereBody));
  ASSERT_EQ(many.size(), 1u);
  EXPECT_NE(many[0].find("body line 1: preprocessor directives (#if) are not allowed in a body: use a const or a "
                         "function instead (and 2 more like it)"),
            std::string::npos);
  // A line continuation could end a comment where the guard sees none.
  const std::vector<std::string> continued = problems_of(with_body(R"(/* *\\\n/ for(;;){} */\n)" + kSphereBody));
  ASSERT_EQ(continued.size(), 1u);
  EXPECT_NE(continued[0].find("body line 1: a backslash (a line continuation) is not allowed in a body"),
            std::string::npos);
  // In the bound too.
  std::string bound = replace(scene(kCodeSphere), R"x("vec4(0.0, 0.0, 0.0, $radius)")x", R"x("vec4(0.0) #")x");
  EXPECT_EQ(problems_of(bound).size(), 1u);
  // A '#' in a comment is no directive.
  EXPECT_TRUE(problems_of(with_body(R"(// step #2\n/* #define */\n)" + kSphereBody)).empty());
}

}  // namespace
