// SPDX-License-Identifier: MIT
// Hoisted values (issue 12): a node file's `//--- hoist` section names values of its params alone
// (a rotation matrix) that the code generator computes once per pixel in fx_hoist(), called first
// in every target's entry, instead of at each field evaluation inside the march and fold loops.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "fx/glsl_validator.h"
#include "fx/graph_io.h"
#include "render_test_support.h"

namespace {

const char* const kTwistedBox = R"({"format": "fxplorer-graph", "version": 1, "output": "render",
  "nodes": [{"id": "boxfold", "type": "box_fold"}, {"id": "twist", "type": "rotate_fold", "params": {"angle": 20.0}},
            {"id": "scaleadd", "type": "scale_offset", "params": {"scale": -1.5}},
            {"id": "fractal", "type": "iterate", "params": {"iterations": 8}},
            {"id": "render", "type": "render", "params": {"camera_position": [5.0, 3.5, -6.5]}}],
  "links": [{"from": "boxfold.out", "to": "twist.prev"}, {"from": "twist.out", "to": "scaleadd.prev"},
            {"from": "scaleadd.out", "to": "fractal.steps"}, {"from": "fractal.out", "to": "render.scene"}]})";

const char* const kNode = R"(/* fxnode
{
  "name": "spun",
  "category": "space",
  "output": "sdf",
  "doc": "Turns a field.",
  "inputs": [{"name": "in", "type": "sdf", "doc": "The field."}],
  "params": [{"name": "angle", "type": "float", "default": 10.0, "min": -180.0, "max": 180.0, "doc": "Degrees."}]
}
*/
//--- instance
return @in(p * $turn);
//--- hoist
HOIST
)";

std::string node_with(const std::string& hoist) {
  std::string text = kNode;
  return text.replace(text.find("HOIST"), 5, hoist);
}

std::string parse_error(const std::string& text) {
  try {
    fx::parse_node_file(text, "spun.glsl");
  } catch (const fx::InputError& e) {
    std::string all;  // every problem, one a line
    for (const auto& d : e.diagnostics()) all += (all.empty() ? "" : "\n") + d.to_string();
    return all;
  }
  return "no error";
}

TEST(Hoist, NodeFilesHoistValuesOfParamsOnly) {
  EXPECT_EQ(parse_error(node_with("mat3 turn = fx_rotation(vec3(0.0, 1.0, 0.0), radians($angle));")), "no error");
  // The body's $turn is a hoisted value only where the section declares it.
  EXPECT_NE(parse_error(node_with("mat3 spin = mat3(1.0);")).find("'$turn' is not a param"), std::string::npos);
  // A field call is per point: it cannot be hoisted out of the march (line 14 of the file).
  EXPECT_EQ(parse_error(node_with("mat3 turn = mat3(@in(vec3(0.0)).d);")),
            "spun.glsl:14: '@in' in a hoisted value: it may depend on params only");
  // One namespace with the params and inputs.
  EXPECT_NE(parse_error(node_with("mat3 turn = mat3(1.0);\nfloat angle = 2.0;")).find("declared twice"),
            std::string::npos);
  EXPECT_NE(parse_error(node_with("mat3 turn = $angel;")).find("'$angel' is not a param"), std::string::npos);
  EXPECT_NE(parse_error(node_with("mat3 turn fx_rotation($angle)")).find("'TYPE NAME = EXPRESSION;'"),
            std::string::npos);
}

TEST(Hoist, RotationsAreComputedOnceBeforeTheMarchInEveryTarget) {
  const fx::NodeLibrary& library = fx::test::builtin_library();
  const fx::Graph graph = fx::parse_graph(kTwistedBox, "twist.json", library);
  for (const fx::TargetInfo& t : fx::codegen_targets()) {
    SCOPED_TRACE(std::string(t.name));
    const fx::GeneratedShader shader = fx::generate_shader(graph, library, {t.target, false});
    const std::string& s = shader.source;
    if (t.target == fx::Target::Display) {  // the display transform alone: no scene, no fold step
      EXPECT_EQ(s.find("Sdf fx_scene(vec3 p) {"), std::string::npos);
      EXPECT_EQ(s.find("fx_hoist"), std::string::npos) << "no hoisted value to compute per resolved pixel";
      EXPECT_TRUE(fx::validate_generated(shader).ok) << fx::validate_generated(shader).log;
      continue;
    }
    // The entry's first statement; the fold step reads the global, the matrix is built in fx_hoist.
    EXPECT_NE(s.find(") {\n  fx_hoist();\n", s.find("// ---- entry point")), std::string::npos);
    EXPECT_NE(s.find("mat3 nh_twist_rotation;"), std::string::npos);
    EXPECT_NE(s.find("fx_fold_rotate(s, nh_twist_rotation);"), std::string::npos);
    const size_t hoist = s.find("void fx_hoist() {");
    ASSERT_NE(hoist, std::string::npos);
    size_t calls = 0;  // the matrix is built once, in fx_hoist, and nowhere else
    for (size_t at = s.find("fx_rotation(normalize("); at != std::string::npos;
         at = s.find("fx_rotation(normalize(", at + 1))
      ++calls;
    EXPECT_EQ(calls, 1u);
    EXPECT_GT(s.find("nh_twist_rotation = "), hoist);
    EXPECT_TRUE(fx::validate_generated(shader).ok) << fx::validate_generated(shader).log;
  }
  // A graph with nothing to hoist is written as before: no fx_hoist at all.
  const fx::GeneratedShader plain = fx::test::shader_for_graph(R"({"format": "fxplorer-graph", "version": 1,
    "output": "render", "nodes": [{"id": "ball", "type": "sphere"}, {"id": "render", "type": "render"}],
    "links": [{"from": "ball.out", "to": "render.scene"}]})");
  EXPECT_EQ(plain.source.find("fx_hoist"), std::string::npos);
}

// The fold steps' terms that depend on params alone (a plane's unit normal, the abs fold's mask,
// the sphere fold's inner scale, the scale-offset terms) are computed in fx_hoist, not in the
// fold loop: llvmpipe moves nothing out of a loop (docs/PERFORMANCE.md, round 6).
TEST(Hoist, FoldStepTermsAreComputedOnceOutsideTheFoldLoop) {
  const fx::NodeLibrary& library = fx::test::builtin_library();
  struct Case {
    const char* file;
    std::vector<std::string> reads, computes;
  };
  const Case cases[] = {
      {"graphs/composed/menger-from-folds.json",
       {"fx_fold_plane(s, nh_zfold_unit_normal, u_zfold_offset);", "fx_fold_abs(s, nh_absfold_mask);",
        "fx_fold_scale_offset(s, u_scaleshift_scale, u_scaleshift_mode, nh_scaleshift_terms);"},
       {"nh_zfold_unit_normal = normalize(u_zfold_normal);",
        "nh_scaleshift_terms = fx_scale_offset_terms(u_scaleshift_scale, u_scaleshift_mode, u_scaleshift_offset);"}},
      {"graphs/composed/mandelbox-from-folds.json",
       {"fx_fold_sphere(s, u_spherefold_min_radius2, u_spherefold_fixed_radius2, nh_spherefold_inner_scale);"},
       {"nh_spherefold_inner_scale = u_spherefold_fixed_radius2 / u_spherefold_min_radius2;"}},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.file);
    const fx::Graph graph = fx::load_graph_file(std::filesystem::path(FX_SOURCE_DIR) / c.file, library);
    const fx::GeneratedShader shader = fx::generate_shader(graph, library, {fx::Target::GlslLive, false});
    const std::string& s = shader.source;
    const size_t hoist = s.find("void fx_hoist() {");
    ASSERT_NE(hoist, std::string::npos);
    for (const std::string& r : c.reads) EXPECT_NE(s.find(r), std::string::npos) << r << "\n" << s;
    for (const std::string& v : c.computes) {
      EXPECT_GT(s.find(v), hoist) << v;
      EXPECT_EQ(s.find(v.substr(v.find(" = ") + 3)), s.find(v) + v.find(" = ") + 3) << "computed elsewhere too: " << v;
    }
    EXPECT_TRUE(fx::validate_generated(shader).ok) << fx::validate_generated(shader).log;
  }
}

// The hoisted matrix follows its uniforms (the viewer's drag, no recompile): a long box turned
// by 90 degrees about z covers what the upright box does.
TEST(Hoist, HoistedRotationFollowsItsUniforms) {
  const char* const graph = R"({"format": "fxplorer-graph", "version": 1, "output": "render",
    "nodes": [{"id": "bar", "type": "box", "params": {"size": [1.2, 0.3, 0.3]}},
              {"id": "turn", "type": "rotate", "params": {"axis": [0.0, 0.0, 1.0], "angle": 0.0}},
              {"id": "render", "type": "render", "params": {"camera_position": [0.0, 0.0, -5.0], "debug": "hit"}}],
    "links": [{"from": "bar.out", "to": "turn.in"}, {"from": "turn.out", "to": "render.scene"}]})";
  constexpr int kW = 64, kH = 36;
  const fx::GeneratedShader lying = fx::test::shader_for_graph(graph);
  fx::test::gl_context();
  fx::Renderer r;
  r.set_shader(lying);
  fx::RenderSettings settings;  // one sample (the default): the raw, unjittered picture
  settings.width = kW;
  settings.height = kH;
  const fx::Image before = r.render(settings);
  ASSERT_TRUE(r.set_param(lying.find_param("turn", "angle")->uniform, {90.0}));
  const size_t programs = r.compiled_programs();
  const fx::Image turned = r.render(settings);
  EXPECT_EQ(r.compiled_programs(), programs);
  // The same program unturned, with the box's sides swapped: what the turn must show.
  ASSERT_TRUE(r.set_param(lying.find_param("turn", "angle")->uniform, {0.0}));
  ASSERT_TRUE(r.set_param(lying.find_param("bar", "size")->uniform, {0.3, 1.2, 0.3}));
  const fx::Image expected = r.render(settings);
  int differ = 0, changed = 0;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      differ += (turned.pixel(x, y)[0] > 0.5f) != (expected.pixel(x, y)[0] > 0.5f);
      changed += (turned.pixel(x, y)[0] > 0.5f) != (before.pixel(x, y)[0] > 0.5f);
    }
  EXPECT_LE(differ, kW * kH / 200);  // the silhouettes' edge pixels at most
  EXPECT_GT(changed, kW * kH / 20);  // the turn moved the picture
}

}  // namespace
