// SPDX-License-Identifier: MIT
// The codegen's table of targets (fx/codegen_targets.h) and what each target emits: only the
// prelude fragments and output functions its entry point and the scheduled nodes reach, node
// bodies indented, uniforms annotated; the CLI lists the table; every example graph compiles for
// every target; the probe target measures distances (headless GL).
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <string>

#include "fx/codegen.h"
#include "fx/codegen_fragments.h"
#include "fx/codegen_targets.h"
#include "fx/distance_probe.h"
#include "fx/glsl_validator.h"
#include "fx/graph_io.h"
#include "render_test_support.h"
#include "test_support.h"

namespace {

namespace fs = std::filesystem;

const fx::NodeLibrary& library() { return fx::test::builtin_library(); }

fx::GeneratedShader generate(const std::string& graph_file, fx::Target target) {
  const fx::Graph g = fx::load_graph_file(fs::path(FX_SOURCE_DIR) / graph_file, library());
  return fx::generate_shader(g, library(), {target, false});
}

bool has(const std::string& source, const std::string& what) { return source.find(what) != std::string::npos; }

int line_count(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }

std::string run(const std::string& args, int* code = nullptr) {
  std::string out;
  FILE* pipe = popen((std::string("\"") + FX_BINARY + "\" " + args + " 2>&1").c_str(), "r");
  if (!pipe) return out;
  char buf[4096];
  for (size_t n; (n = fread(buf, 1, sizeof buf, pipe)) > 0;) out.append(buf, n);
  int status = pclose(pipe);
  if (code) *code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return out;
}

TEST(CodegenTargets, TheTableNamesEveryTargetOnceInEnumOrder) {
  const auto targets = fx::codegen_targets();
  ASSERT_GE(targets.size(), 4u);
  std::string names;
  for (size_t i = 0; i < targets.size(); ++i) {
    EXPECT_EQ(static_cast<size_t>(targets[i].target), i);
    EXPECT_EQ(&fx::target_info(targets[i].target), &targets[i]);
    EXPECT_EQ(fx::find_target(targets[i].name), &targets[i]) << "names are unique";
    EXPECT_FALSE(targets[i].entry.empty());
    EXPECT_FALSE(targets[i].summary.empty());
    names += (i ? ", " : "") + std::string(targets[i].name);
  }
  EXPECT_EQ(fx::target_names(), names);
  EXPECT_EQ(fx::find_target("vulkan"), nullptr);
  EXPECT_TRUE(fx::target_names(true).starts_with("glsl, shadertoy"));
  EXPECT_FALSE(fx::target_info(fx::Target::Probe).exported) << "the probe is the viewer's, not an export";
  EXPECT_TRUE(fx::target_info(fx::Target::Shadertoy).bakes);
  EXPECT_EQ(fx::target_info(fx::Target::Shadertoy).dialect, fx::GlslDialect::ShadertoyEs300);
}

TEST(CodegenTargets, CompileHelpAndTargetOptionComeFromTheTable) {
  int code = -1;
  const std::string help = run("compile --help", &code);
  EXPECT_EQ(code, 0);
  for (const fx::TargetInfo& t : fx::codegen_targets()) {
    EXPECT_TRUE(has(help, std::string(t.name) + ": ")) << t.name << " missing from:\n" << help;
    const std::string shader =
        run("compile --target " + std::string(t.name) + " " FX_SOURCE_DIR "/graphs/examples/mandelbulb.json", &code);
    EXPECT_EQ(code, 0) << t.name << ": " << shader.substr(0, 400);
    EXPECT_TRUE(has(shader, ", target " + std::string(t.name) + ",")) << t.name;
  }
  run("compile --target vulkan " FX_SOURCE_DIR "/graphs/examples/mandelbulb.json", &code);
  EXPECT_EQ(code, 2);
}

TEST(CodegenTargets, EveryExampleGraphCompilesAndValidatesForEveryTarget) {
  const auto paths = fx::test::example_graph_files();
  ASSERT_FALSE(paths.empty());
  for (const fs::path& path : paths) {
    const fx::Graph graph = fx::load_graph_file(path, library());
    for (const fx::TargetInfo& t : fx::codegen_targets()) {
      SCOPED_TRACE(path.string() + " [" + std::string(t.name) + "]");
      const fx::GeneratedShader shader = fx::generate_shader(graph, library(), {t.target, false});
      EXPECT_EQ(shader.target, t.target);
      const fx::ValidationResult r = fx::validate_generated(shader);
      EXPECT_TRUE(r.ok) << r.log;
    }
  }
}

TEST(CodegenTargets, FoldFragmentsAppearOnlyWhereAFoldIsUsed) {
  const std::string bulb = generate("graphs/examples/mandelbulb.json", fx::Target::Glsl).source;
  for (const char* fn : {"fx_fold_box", "fx_fold_sphere", "fx_fold_menger", "fx_fold_icosahedral", "fx_fold_de"})
    EXPECT_FALSE(has(bulb, fn)) << fn << " in the Mandelbulb's shader";
  EXPECT_TRUE(has(bulb, "vec4 fx_trap_apply(")) << "the one fold helper the mandelbulb node calls";
  const std::string sphere = fx::generate_shader(fx::parse_graph(R"({"format": "fxplorer-graph", "version": 1,
    "nodes": [{"id": "ball", "type": "sphere"}, {"id": "render", "type": "render"}],
    "links": [{"from": "ball.out", "to": "render.scene"}]})",
                                                                 "g.json", library()),
                                                 library())
                                 .source;
  EXPECT_FALSE(has(sphere, "// ---- nodes/core/folds.glsl")) << "no heading for a fragment file with nothing used";
  EXPECT_FALSE(has(sphere, "fx_phong_term")) << "unlit: no Phong shading";
  const std::string box = generate("graphs/composed/mandelbox-from-folds.json", fx::Target::Glsl).source;
  for (const char* fn :
       {"void fx_fold_box(", "void fx_fold_sphere(", "void fx_fold_scale_offset(", "float fx_fold_de("})
    EXPECT_TRUE(has(box, fn)) << fn << " missing from the composed Mandelbox";
  EXPECT_FALSE(has(box, "fx_fold_menger")) << "the Menger fold is not in a Mandelbox";
  EXPECT_TRUE(has(box, "// ---- nodes/core/folds.glsl"));
}

TEST(CodegenTargets, AlbedoAtAndTheRendererAppearOnlyInTargetsThatCallThem) {
  struct Expect {
    fx::Target target;
    bool albedo_at, renders, normal;
  };
  for (const Expect& e :
       {Expect{fx::Target::Glsl, false, true, true}, Expect{fx::Target::Shadertoy, false, true, true},
        Expect{fx::Target::Field, true, false, true}, Expect{fx::Target::Probe, false, false, false}}) {
    SCOPED_TRACE(fx::target_info(e.target).name);
    const std::string s = generate("graphs/examples/mandelbulb.json", e.target).source;
    EXPECT_EQ(has(s, "vec3 fx_albedo_at("), e.albedo_at);
    EXPECT_EQ(has(s, "vec3 fx_render_pixel("), e.renders);
    EXPECT_EQ(has(s, "float fx_march("), e.renders);
    EXPECT_EQ(has(s, "vec3 fx_display("), e.renders);
    EXPECT_EQ(has(s, "vec3 fx_normal("), e.normal);
    EXPECT_TRUE(has(s, "Sdf fx_scene(vec3 p) {")) << "every target evaluates the scene";
    // Node functions are declarations too: the light and sky only where pixels are shaded, the
    // colour node also where the field target writes vertex albedo.
    EXPECT_EQ(has(s, "vec3 n_sun(Surface s, vec3 albedo)"), e.renders);
    EXPECT_EQ(has(s, "vec3 n_sky(Surface s)"), e.renders);
    EXPECT_EQ(has(s, "vec3 n_paint(Surface s)"), e.renders || e.albedo_at);
    EXPECT_EQ(has(s, "fx_light_visibility"), e.renders);
  }
}

TEST(CodegenTargets, TheExampleShaderIsShortAndReadsWell) {
  const std::string s = generate("graphs/examples/mandelbulb.json", fx::Target::Glsl).source;
  // 584 lines when the prelude was emitted whole; 366 (63%) with only the used declarations and
  // the same picture; 427 (73%) once the automatic scene bound and the trigonometry-free z^8
  // (issue 12) added code the example runs; 516 (88%) with the cone pre-pass (mode 2) and the
  // stats mode's counters (mode 3); 786 (135%) once the render node carried the thin lens and the path
  // integrator (issue 14: chosen by uniforms, so every shader of the node holds them); 826 (141%)
  // with the AOV mode (mode 4, `render --passes`) and the squares adaptive sampling sums. Emitting
  // the prelude whole again would add every unused helper: the bound, and a fold helper the
  // example never calls, catch that.
  EXPECT_LE(line_count(s), 584 * 145 / 100) << s;
  EXPECT_FALSE(has(s, "fx_fold_box")) << "a prelude helper the example does not use";
  EXPECT_TRUE(has(s, "uniform float u_bulb_power = 8.0;  // ")) << "a range comment";
  EXPECT_TRUE(has(s, "uniform int u_render_threshold = 1;  // 0 absolute, 1 footprint")) << "enum options";
  EXPECT_TRUE(has(s, "// [bulb] mandelbulb\nSdf n_bulb(vec3 p) {"));
  // A multi-line node body is indented inside its function.
  const size_t bulb = s.find("Sdf n_bulb(vec3 p) {\n");
  ASSERT_NE(bulb, std::string::npos) << s;
  const size_t body = bulb + std::string("Sdf n_bulb(vec3 p) {\n").size();
  EXPECT_EQ(s.substr(body, 2), "  ") << s.substr(bulb, 200);
}

TEST(CodegenTargets, ErrorsInAFragmentStillNameItsFileAndLine) {
  const fx::GeneratedShader shader = generate("graphs/examples/mandelbulb.json", fx::Target::Glsl);
  const size_t at = shader.source.find("struct Sdf {");
  ASSERT_NE(at, std::string::npos);
  const int line =
      1 + static_cast<int>(std::count(shader.source.begin(), shader.source.begin() + static_cast<long>(at), '\n'));
  const auto* origin = shader.origin_of_line(line);
  ASSERT_NE(origin, nullptr);
  EXPECT_EQ(origin->file, "nodes/core/prelude.glsl");
  const std::string prelude = fx::test::read_file_bytes(fs::path(FX_SOURCE_DIR) / "nodes/core/prelude.glsl");
  const size_t in_file = prelude.find("struct Sdf {");
  EXPECT_EQ(origin->line,
            1 + static_cast<int>(std::count(prelude.begin(), prelude.begin() + static_cast<long>(in_file), '\n')));
}

TEST(CodegenFragments, DeclarationsCarryTheirCommentsNamesAndUses) {
  const std::string glsl =
      "// File header, detached by the blank line.\n"
      "\n"
      "// The constant.\n"
      "const float A = 1.0, B = 2.0;\n"
      "struct S {\n"
      "  float x;\n"
      "};\n"
      "Sdf proto(vec3 p);\n"
      "\n"
      "/* a block\n"
      "   comment */\n"
      "float f(float a,\n"
      "        float b) {\n"
      "  return helper(a) + s.member;  // calls(notme)\n"
      "}\n"
      "#define X 1\n"
      "float g_value = f(A, B); float h_value;\n";
  const auto decls = fx::passes::split_declarations(glsl);
  ASSERT_EQ(decls.size(), 6u);
  EXPECT_EQ(decls[0].names, (std::vector<std::string>{"A", "B"}));
  EXPECT_EQ(decls[0].first_line, 2) << "its comment belongs to it";
  EXPECT_EQ(decls[0].line_count, 2);
  EXPECT_TRUE(decls[0].blank_before);
  EXPECT_EQ(decls[1].names, std::vector<std::string>{"S"});
  EXPECT_FALSE(decls[1].blank_before);
  EXPECT_EQ(decls[2].names, std::vector<std::string>{"proto"});
  EXPECT_EQ(decls[3].names, std::vector<std::string>{"f"});
  EXPECT_EQ(decls[3].first_line, 9);
  EXPECT_EQ(decls[3].line_count, 6);
  EXPECT_TRUE(decls[3].uses.count("helper"));
  EXPECT_FALSE(decls[3].uses.count("member")) << ".members are not names";
  EXPECT_FALSE(decls[3].uses.count("notme")) << "comments are not code";
  EXPECT_TRUE(decls[4].always) << "preprocessor lines are always kept";
  EXPECT_EQ(decls[5].names, (std::vector<std::string>{"g_value", "h_value"}));
  EXPECT_TRUE(decls[5].uses.count("f"));
}

TEST(CodegenFragments, AUserPreludeFragmentIsCutToWhatIsUsed) {
  fx::NodeLibrary lib = fx::NodeLibrary::builtin();
  const fs::path dir = fs::temp_directory_path() / ("fx_fragments_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  {
    std::FILE* f = std::fopen((dir / "helpers.glsl").string().c_str(), "w");
    std::fputs(
        "// Helpers.\n\nfloat fx_user_used(float x) { return x * 2.0; }\n\nfloat fx_user_unused() { return 1.0; }\n",
        f);
    std::fclose(f);
    f = std::fopen((dir / "ball2.glsl").string().c_str(), "w");
    std::fputs(
        "/* fxnode\n{\"name\": \"ball2\", \"category\": \"test\", \"output\": \"sdf\", \"doc\": \"A ball.\"}\n*/\n"
        "//--- instance\nreturn Sdf(length(p) - fx_user_used(0.25), fx_trap_init());\n",
        f);
    std::fclose(f);
  }
  std::vector<fx::Diagnostic> problems;
  lib.add_directory(dir, problems);
  fs::remove_all(dir);
  ASSERT_TRUE(problems.empty()) << problems.front().to_string();
  const fx::Graph g = fx::parse_graph(R"({"format": "fxplorer-graph", "version": 1,
    "nodes": [{"id": "b", "type": "ball2"}, {"id": "render", "type": "render"}],
    "links": [{"from": "b.out", "to": "render.scene"}]})",
                                      "g.json", lib);
  const fx::GeneratedShader shader = fx::generate_shader(g, lib);
  EXPECT_TRUE(has(shader.source, "float fx_user_used(float x)"));
  EXPECT_FALSE(has(shader.source, "fx_user_unused"));
  EXPECT_TRUE(fx::validate_generated(shader).ok);
}

// The probe target through the engine's DistanceProbe: a sphere's distances, in batches larger
// than one draw, following a param change.
TEST(DistanceProbe, MeasuresTheSceneDistanceAtEveryPoint) {
  fx::test::gl_context();
  const fx::Graph g = fx::parse_graph(R"({"format": "fxplorer-graph", "version": 1,
    "nodes": [{"id": "ball", "type": "sphere", "params": {"radius": 0.5}}, {"id": "render", "type": "render"}],
    "links": [{"from": "ball.out", "to": "render.scene"}]})",
                                      "g.json", library());
  fx::DistanceProbe probe;
  ASSERT_TRUE(probe.set_graph(g, library()));
  std::vector<std::array<double, 3>> points;
  for (int i = 0; i < fx::DistanceProbe::kPoints + 44; ++i) points.push_back({0.01 * i, 0.0, 0.0});
  std::vector<float> d = probe.distances(points);
  ASSERT_EQ(d.size(), points.size());
  for (size_t i = 0; i < points.size(); ++i) EXPECT_NEAR(d[i], points[i][0] - 0.5, 1e-4) << i;
  probe.set_param("u_ball_radius", {1.0});
  d = probe.distances({{{0.0, 3.0, 0.0}}});
  ASSERT_EQ(d.size(), 1u);
  EXPECT_NEAR(d[0], 2.0, 1e-4);
}

// The viewer rebuilds the probe at every topology or enum change: one that leaves the field's
// program alone (a shading enum, another default) keeps it and takes the new defaults.
TEST(DistanceProbe, ARebuildWithTheSameFieldLinksNothing) {
  fx::test::gl_context();
  auto scene = [](const char* ball, const char* shadows) {
    return fx::parse_graph(std::string(R"({"format": "fxplorer-graph", "version": 1,
      "nodes": [)") + ball + R"(, {"id": "sun", "type": "phong", "params": {"shadows": ")" +
                               shadows +
                               R"("}}, {"id": "render", "type": "render"}],
      "links": [{"from": "ball.out", "to": "render.scene"}, {"from": "sun.out", "to": "render.light"}]})",
                           "g.json", library());
  };
  fx::DistanceProbe probe;
  ASSERT_TRUE(
      probe.set_graph(scene(R"({"id": "ball", "type": "sphere", "params": {"radius": 0.5}})", "hard"), library()));
  EXPECT_EQ(probe.linked_programs(), 1);
  ASSERT_TRUE(
      probe.set_graph(scene(R"({"id": "ball", "type": "sphere", "params": {"radius": 1.5}})", "soft"), library()));
  EXPECT_EQ(probe.linked_programs(), 1) << "a shading enum and a default: the same field program";
  std::vector<float> d = probe.distances({{{3.0, 0.0, 0.0}}});
  ASSERT_EQ(d.size(), 1u);
  EXPECT_NEAR(d[0], 1.5, 1e-4) << "the kept program draws with the new graph's radius";
  ASSERT_TRUE(probe.set_graph(scene(R"({"id": "ball", "type": "box"})", "soft"), library()));
  EXPECT_EQ(probe.linked_programs(), 2) << "another field: linked again";
}

}  // namespace
