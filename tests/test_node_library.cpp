// SPDX-License-Identifier: MIT
// The node library: every node's metadata is complete and GPU-safe, and every node compiles in
// isolation, through the real code generator and glslang, for both targets (GL 4.5 core with
// uniforms, Shadertoy GLSL ES 3.00 baked), with its optional inputs unconnected and connected.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "fx/codegen.h"
#include "fx/glsl_validator.h"
#include "fx/graph_io.h"
#include "fx/node_library.h"

namespace {

const fx::NodeLibrary& library() {
  static const fx::NodeLibrary lib = fx::NodeLibrary::builtin();
  return lib;
}

// A node that produces each port type, used to feed a tested node's inputs.
const char* feeder(fx::PortType t) {
  switch (t) {
    case fx::PortType::Sdf: return "sphere";
    case fx::PortType::Fold: return "box_fold";
    case fx::PortType::Color: return "solid_color";
    case fx::PortType::Light: return "ambient_light";
    case fx::PortType::Effect: return "vignette";
    case fx::PortType::Float: return "float_value";
    case fx::PortType::Vec3: return "vec3_value";
    default: return "";
  }
}

struct GraphText {
  std::vector<std::string> nodes;
  std::vector<std::pair<std::string, std::string>> links;
  void node(const std::string& id, const std::string& type) {
    nodes.push_back(R"({"id": ")" + id + R"(", "type": ")" + type + R"("})");
  }
  void link(const std::string& from, const std::string& to) { links.emplace_back(from, to); }
  std::string json(const std::string& title) const {
    std::ostringstream out;
    out << R"({"format": "fxplorer-graph", "version": 1, "title": ")" << title
        << R"(", "output": "render", "nodes": [)";
    for (size_t i = 0; i < nodes.size(); ++i) out << (i ? ", " : "") << nodes[i];
    out << R"(], "links": [)";
    for (size_t i = 0; i < links.size(); ++i)
      out << (i ? ", " : "") << R"({"from": ")" << links[i].first << R"(", "to": ")" << links[i].second << R"("})";
    out << "]}";
    return out.str();
  }
};

// The smallest graph that reaches `def` from the render node, according to its output type.
// connect_optional also feeds every optional input.
std::string isolation_graph(const fx::NodeDef& def, bool connect_optional) {
  GraphText g;
  g.node("render", "render");
  g.node("x", def.name);
  for (size_t i = 0; i < def.inputs.size(); ++i) {
    const fx::PortDef& in = def.inputs[i];
    if (in.optional && !connect_optional) continue;
    const std::string id = "in" + std::to_string(i);
    g.node(id, feeder(in.type));
    g.link(id + ".out", "x." + in.name);
  }
  const auto scene_sphere = [&] {
    g.node("ball", "sphere");
    g.link("ball.out", "render.scene");
  };
  switch (def.output) {
    case fx::PortType::Sdf: g.link("x.out", "render.scene"); break;
    case fx::PortType::Fold:
      g.node("it", "iterate");
      g.link("x.out", "it.steps");
      g.link("it.out", "render.scene");
      break;
    case fx::PortType::Color:
      scene_sphere();
      g.link("x.out", "render.color");
      break;
    case fx::PortType::Light:
      scene_sphere();
      g.link("x.out", "render.light");
      break;
    case fx::PortType::Effect:
      scene_sphere();
      g.link("x.out", "render.effect");
      break;
    case fx::PortType::Float:
      scene_sphere();
      g.link("x.out", "ball.radius");
      break;
    case fx::PortType::Vec3:
      g.node("move", "translate");
      g.node("ball", "sphere");
      g.link("ball.out", "move.in");
      g.link("move.out", "render.scene");
      g.link("x.out", "move.offset");
      break;
    default: break;
  }
  return g.json("isolation: " + def.name);
}

std::string errors_of(const fx::ValidationResult& r) {
  std::string s;
  for (const auto& e : r.errors) s += "  line " + std::to_string(e.line) + " [" + e.node_id + "] " + e.message + "\n";
  return s.empty() ? r.log : s;
}

std::vector<const fx::NodeDef*> library_nodes() {
  std::vector<const fx::NodeDef*> out;
  for (const fx::NodeDef* def : library().all())
    if (def->output != fx::PortType::None) out.push_back(def);
  return out;
}

TEST(NodeLibrary, HasTheIssueNodes) {
  for (const char* name : {"mandelbulb",
                           "mandelbox",
                           "quaternion_julia",
                           "sierpinski",
                           "menger",
                           "kifs",
                           "apollonian",
                           "sphere",
                           "box",
                           "rounded_box",
                           "torus",
                           "plane",
                           "cylinder",
                           "union",
                           "intersection",
                           "subtraction",
                           "smooth_union",
                           "translate",
                           "rotate",
                           "scale",
                           "mirror",
                           "repeat",
                           "half_space_cut",
                           "box_fold",
                           "sphere_fold",
                           "abs_fold",
                           "plane_fold",
                           "menger_fold",
                           "sierpinski_fold",
                           "rotate_fold",
                           "scale_offset",
                           "bulb_power",
                           "quat_square",
                           "iterate",
                           "cosine_palette",
                           "gradient",
                           "rainbow",
                           "trap_mix",
                           "solid_color",
                           "trap_color",
                           "trap_shade",
                           "trap_ao",
                           "step_ao",
                           "normal_ao",
                           "phong",
                           "directional_light",
                           "background_solid",
                           "background_gradient",
                           "glow",
                           "fog",
                           "time",
                           "sine",
                           "mix_float",
                           "remap"}) {
    EXPECT_NE(library().find(name), nullptr) << name;
  }
}

TEST(NodeLibrary, EveryNodeAndParamIsDocumentedAndBounded) {
  for (const fx::NodeDef* def : library_nodes()) {
    SCOPED_TRACE(def->name);
    EXPECT_FALSE(def->doc.empty());
    EXPECT_TRUE(!def->instance_glsl.empty() || def->group) << "an instance body, or a group file";
    for (const fx::PortDef& in : def->inputs) EXPECT_FALSE(in.doc.empty()) << "input " << in.name;
    for (const fx::ParamDef& p : def->params) {
      SCOPED_TRACE(p.name);
      EXPECT_FALSE(p.doc.empty());
      if (p.type == fx::ParamType::Enum) {
        EXPECT_GE(p.options.size(), 2u);
        continue;
      }
      if (p.type == fx::ParamType::Bool) continue;
      ASSERT_TRUE(p.has_range) << "numeric params carry a range";
      EXPECT_LT(p.min, p.max);
      for (double v : fx::value_components(p.default_value)) {
        EXPECT_GE(v, p.min);
        EXPECT_LE(v, p.max);
      }
      // Loop counts stay GPU-safe (no watchdog resets from one slider): 250 is what Mandelbulber2's
      // scenes use (121 of its 139 examples), with a bailout that ends most orbits far sooner, and
      // the renderer splits a slow program's draws by its time budget (gl/draw_scheduler.h).
      if (p.type == fx::ParamType::Int && p.name.find("iteration") != std::string::npos) {
        EXPECT_LE(p.max, 250.0);
      }
      if (p.type == fx::ParamType::Int && (p.name.find("steps") != std::string::npos || p.name == "samples")) {
        EXPECT_LE(p.max, 512.0);
      }
    }
  }
}

TEST(NodeLibrary, EveryNodeCompilesInIsolationForBothTargets) {
  int checked = 0;
  for (const fx::NodeDef* def : library_nodes()) {
    for (bool connect : {false, true}) {
      SCOPED_TRACE(def->name + (connect ? " (optional inputs connected)" : ""));
      const std::string json = isolation_graph(*def, connect);
      fx::Graph graph;
      ASSERT_NO_THROW(graph = fx::parse_graph(json, def->name + ".json", library())) << json;
      const fx::GeneratedShader glsl = fx::generate_shader(graph, library(), {fx::Target::Glsl, false});
      const fx::ValidationResult g = fx::validate_generated(glsl, fx::GlslDialect::Desktop450);
      EXPECT_TRUE(g.ok) << "GL 4.5:\n" << errors_of(g);
      const fx::GeneratedShader toy = fx::generate_shader(graph, library(), {fx::Target::Shadertoy, true});
      const fx::ValidationResult t = fx::validate_generated(toy, fx::GlslDialect::ShadertoyEs300);
      EXPECT_TRUE(t.ok) << "Shadertoy ES 3.00:\n" << errors_of(t);
      ++checked;
    }
  }
  EXPECT_GE(checked, 2 * 60);
}

// The uniform build exposes every param of the tested node as a uniform with its default.
TEST(NodeLibrary, ParamsBecomeUniformsWithTheirDefaults) {
  const fx::NodeDef* def = library().find("mandelbox");
  ASSERT_NE(def, nullptr);
  const fx::Graph graph = fx::parse_graph(isolation_graph(*def, false), "mandelbox.json", library());
  const fx::GeneratedShader glsl = fx::generate_shader(graph, library(), {fx::Target::Glsl, false});
  const fx::ParamSlot* scale = glsl.find_param("x", "scale");
  ASSERT_NE(scale, nullptr);
  ASSERT_EQ(scale->value.size(), 1u);
  EXPECT_NEAR(scale->value[0], 2.8, 1e-9);  // the seed's Mandelbox scale
}

}  // namespace
