// SPDX-License-Identifier: MIT
// fxplorer export (editor/cli/cmd_export.cpp) without a browser: the page is self-contained, carries
// the "webgl2" target's shader and its param table, gives its graph back to `fxplorer extract`
// byte for byte, and refuses bad "exposed" lists and outputs with one line and exit 2. The page
// running in Chromium is tests/web/test_web_page.cpp (ctest -L web).
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>

#include "fx/codegen.h"
#include "fx/glsl_validator.h"
#include "fx/graph_io.h"
#include "fx/graph_validation.h"
#include "model/editor_document.h"
#include "render_cli_test.h"
#include "test_support.h"

namespace {

namespace fs = std::filesystem;

const std::string kBulb = std::string(FX_SOURCE_DIR) + "/graphs/examples/mandelbulb.json";

class WebExport : public fx::test::FolderCliTest {
 protected:
  // The bulb example with `edit` applied to its JSON, written as g.json.
  std::string bulb_with(const std::function<void(nlohmann::json&)>& edit) {
    nlohmann::json j = nlohmann::json::parse(fx::test::read_file_bytes(kBulb));
    edit(j);
    std::ofstream(dir_ / "g.json") << j.dump(2);
    return "g.json";
  }

  // The JSON of one of the page's <script type="application/json"> blocks, as the browser reads it.
  static nlohmann::json block(const std::string& page, const std::string& id) {
    const std::string open = "<script type=\"application/json\" id=\"" + id + "\">";
    const size_t begin = page.find(open);
    if (begin == std::string::npos) return nullptr;
    const size_t end = page.find("</script>", begin);
    return nlohmann::json::parse(page.substr(begin + open.size(), end - begin - open.size()));
  }
};

TEST_F(WebExport, ThePageIsSelfContainedAndCarriesTheWebglShaderAndParams) {
  std::string err;
  ASSERT_EQ(fxplorer("export '" + kBulb + "' -o page.html --size 320x200 --samples 64", nullptr, &err), 0) << err;
  const std::string page = fx::test::read_file_bytes(dir_ / "page.html");
  EXPECT_TRUE(page.starts_with("<!DOCTYPE html>"));
  EXPECT_NE(page.find("<title>Coloured Mandelbulb</title>"), std::string::npos);
  EXPECT_NE(page.find("getContext(\"webgl2\""), std::string::npos);
  // Nothing fetched: no external script, style, image or module, no URL at all.
  for (const char* outside : {"src=", "href=", "<link", "import(", "fetch(", "http://", "https://", "@FX_"})
    EXPECT_EQ(page.find(outside), std::string::npos) << outside;
  const nlohmann::json config = block(page, "fxplorer-config");
  ASSERT_TRUE(config.is_object());
  EXPECT_EQ(config["width"], 320);
  EXPECT_EQ(config["height"], 200);
  EXPECT_EQ(config["samples"], 64);
  const std::string shader = config["shader"];
  EXPECT_TRUE(shader.starts_with("#version 300 es\n"));
  EXPECT_NE(shader.find("precision highp float;"), std::string::npos);
  EXPECT_NE(shader.find("uniform float u_bulb_power;  // "), std::string::npos) << "ES uniforms take no initialiser";
  EXPECT_NE(shader.find("uniform vec3 u_render_camera_position;"), std::string::npos) << "the orbit's uniform";
  EXPECT_EQ(config["camera"]["position"], "render.camera_position");
  // Every uniform with its value; no "exposed" in the file: the sdf node's params and the exposure.
  bool power = false;
  for (const auto& p : config["params"])
    if (p["uniform"] == "u_bulb_power") power = p["value"] == nlohmann::json::array({8.0}) && p["type"] == "float";
  EXPECT_TRUE(power) << config["params"].dump();
  const auto exposed = config["exposed"].get<std::vector<std::string>>();
  EXPECT_NE(std::find(exposed.begin(), exposed.end(), "bulb.power"), exposed.end());
  EXPECT_EQ(exposed.back(), "render.exposure");
  for (const std::string& name : exposed)
    EXPECT_TRUE(name.starts_with("bulb.") || name == "render.exposure") << name << ": not a shape param";
  // The same shader as `compile --target webgl2`, and glslang accepts it as ES 3.00.
  std::string compiled;
  ASSERT_EQ(fxplorer("compile --target webgl2 '" + kBulb + "'", &compiled), 0);
  EXPECT_EQ(compiled, shader);
}

TEST_F(WebExport, ACodeNodesParamsAreSlidersWithTheirDeclaredRangeAndDoc) {
  // A code sdf declares its params in the graph, not in a node file: the page must read them there.
  const fs::path graph = fs::path(FX_SOURCE_DIR) / "tests/fuzz/corpus/graph/2da8eeaafa13201c50ed1ce0f7ba772c37409f7d";
  std::string err;
  ASSERT_EQ(fxplorer("export '" + graph.string() + "' -o page.html --size 64x40", nullptr, &err), 0) << err;
  const nlohmann::json config = block(fx::test::read_file_bytes(dir_ / "page.html"), "fxplorer-config");
  const auto exposed = config["exposed"].get<std::vector<std::string>>();
  EXPECT_NE(std::find(exposed.begin(), exposed.end(), "ball.radius"), exposed.end()) << "a code sdf is a shape";
  bool radius = false;
  for (const auto& p : config["params"])
    if (p["node"] == "ball" && p["param"] == "radius")
      radius =
          p["doc"] == "Radius." && p["min"] == 0.001 && p["max"] == 100.0 && p["value"] == nlohmann::json::array({1.1});
  EXPECT_TRUE(radius) << config["params"].dump();
}

TEST_F(WebExport, ExtractGivesTheGraphBackByteForByte) {
  // Text that could end or change a <script> element, in the title and the description.
  const std::string g = bulb_with([](nlohmann::json& j) {
    j["title"] = "Bulb </script><script>alert(1)</script> & <b>";
    j["description"] = "<!-- not a comment --> <\\/ stays";
    j["exposed"] = {"bulb.power", "render.exposure"};
  });
  ASSERT_EQ(fxplorer("export " + g + " -o page.html"), 0);
  const std::string page = fx::test::read_file_bytes(dir_ / "page.html");
  EXPECT_NE(page.find("<title>Bulb &lt;/script&gt;&lt;script&gt;alert(1)&lt;/script&gt; &amp; &lt;b&gt;</title>"),
            std::string::npos);
  EXPECT_EQ(page.find("<!-- not"), std::string::npos) << "escaped inside the script element";
  std::string out, err;
  ASSERT_EQ(fxplorer("extract page.html", &out, &err), 0) << err;
  const fx::Graph graph = fx::load_graph_file(dir_ / g, fx::NodeLibrary::builtin());
  EXPECT_EQ(out, fx::serialize_graph(graph));
  EXPECT_EQ(block(page, "fxplorer-graph"), nlohmann::json::parse(out)) << "what the browser reads is the graph too";
  EXPECT_EQ(graph.exposed, (std::vector<std::string>{"bulb.power", "render.exposure"}));
  // A canonical file comes back as the same bytes; -o writes it.
  std::ofstream(dir_ / "canonical.json") << out;
  ASSERT_EQ(fxplorer("export canonical.json -o again.html"), 0);
  ASSERT_EQ(fxplorer("extract again.html -o back.json"), 0);
  EXPECT_EQ(fx::test::read_file_bytes(dir_ / "back.json"), out);
  EXPECT_EQ(block(fx::test::read_file_bytes(dir_ / "again.html"), "fxplorer-config")["exposed"],
            nlohmann::json::array({"bulb.power", "render.exposure"}));
  // A page without a graph is bad input.
  std::ofstream(dir_ / "other.html") << "<!DOCTYPE html><p>hello</p>";
  EXPECT_EQ(fxplorer("extract other.html", &out, &err), 2);
  EXPECT_EQ(err, "other.html: the page carries no fxplorer graph (only pages of fxplorer export do)\n");
}

TEST_F(WebExport, BadExposedParamsAreOneLineEachWithDidYouMean) {
  const std::string g = bulb_with(
      [](nlohmann::json& j) { j["exposed"] = {"bulb.pwer", "blub.power", "bulb.power", "bulb.power", "power", 3}; });
  std::string out, err;
  EXPECT_EQ(fxplorer("export " + g + " -o page.html", &out, &err), 2);
  // The reader's structural problems come first; the semantic ones follow once the shape is right.
  EXPECT_EQ(err,
            "g.json: at /exposed/4: 'power' is not \"node.param\" (one dot between a node id and a param name)\n"
            "g.json: at /exposed/5: an exposed param is a string \"node.param\", e.g. \"bulb.power\"\n");
  EXPECT_FALSE(fs::exists(dir_ / "page.html"));
  bulb_with([](nlohmann::json& j) { j["exposed"] = {"bulb.pwer", "blub.power", "bulb.power", "bulb.power"}; });
  EXPECT_EQ(fxplorer("export " + g + " -o page.html", &out, &err), 2);
  EXPECT_NE(err.find("g.json: node 'bulb' at /exposed/0: node type 'mandelbulb' has no param 'pwer' (did you mean "
                     "'power'?); params: "),
            std::string::npos)
      << err;
  EXPECT_NE(err.find("g.json: node 'blub' at /exposed/1: exposes a param of missing node 'blub' (did you mean "
                     "'bulb'?)\n"),
            std::string::npos)
      << err;
  EXPECT_NE(err.find("g.json: node 'bulb' at /exposed/3: bulb.power is exposed twice (first at /exposed/2)\n"),
            std::string::npos)
      << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 3) << err;
  EXPECT_FALSE(fs::exists(dir_ / "page.html"));
  // `check` reads the same list: the problems are the graph's, whatever writes the page.
  EXPECT_EQ(fxplorer("check " + g, &out, &err), 2);
  EXPECT_NE(err.find("/exposed/0"), std::string::npos) << err;
}

TEST_F(WebExport, AnExposedParamMustReachTheShaderAndOutputsAreChecked) {
  const std::string g = bulb_with([](nlohmann::json& j) {
    j["nodes"].push_back({{"id", "spare"}, {"type", "sphere"}});
    j["exposed"] = {"spare.radius"};
  });
  std::string err;
  EXPECT_EQ(fxplorer("export " + g + " -o page.html", nullptr, &err), 2);
  EXPECT_EQ(err,
            "g.json: node 'spare' at /exposed/0: exposes spare.radius, but node 'spare' does not reach the output\n");
  EXPECT_FALSE(fs::exists(dir_ / "page.html"));
  // A param a link drives has no uniform of its own: refused, though the graph itself is fine.
  bulb_with([](nlohmann::json& j) {
    j["nodes"].push_back({{"id", "t"}, {"type", "time"}});
    j["links"].push_back({{"from", "t.out"}, {"to", "bulb.power"}});
    j["exposed"] = {"bulb.power"};
  });
  EXPECT_EQ(fxplorer("check " + g), 0);
  EXPECT_EQ(fxplorer("export " + g + " -o page.html", nullptr, &err), 2);
  EXPECT_EQ(err,
            "g.json: node 'bulb' at /exposed/0: exposes bulb.power, but a link drives it: it has no value to slide\n");
  fs::create_directories(dir_ / "folder.html");
  EXPECT_EQ(fxplorer("export '" + kBulb + "' -o folder.html", nullptr, &err), 2);
  EXPECT_TRUE(err.starts_with("folder.html: ")) << err;
  EXPECT_EQ(fxplorer("export '" + kBulb + "' -o no/such/page.html", nullptr, &err), 2);
  EXPECT_TRUE(err.starts_with("no/such/page.html: cannot write: folder no/such")) << err;
  for (const char* size : {"0x10", "10", "5000x10", "10x10x"}) {
    EXPECT_EQ(fxplorer("export '" + kBulb + "' -o page.html --size " + size, nullptr, &err), 2) << size;
    EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  }
  EXPECT_EQ(fxplorer("export '" + kBulb + "' -o page.html --samples 0", nullptr, &err), 2);
  EXPECT_FALSE(fs::exists(dir_ / "page.html"));
}

// Deleting a node in the editor drops its exposed params (so the graph stays valid); undo brings
// them back with the node.
TEST(WebExposed, DeletingANodeDropsItsEntriesAndUndoRestoresThem) {
  const fx::NodeLibrary& library = fx::NodeLibrary::builtin();
  fx::Graph g = fx::load_graph_file(kBulb, library);
  g.nodes.push_back({"ball", "sphere", {}, {0, 0}});
  g.exposed = {"ball.radius", "bulb.power"};
  fx::editor::EditorDocument doc(library, g);
  doc.apply(fx::editor::DeleteNodes{{"ball"}});
  EXPECT_EQ(doc.graph().exposed, std::vector<std::string>{"bulb.power"});
  EXPECT_TRUE(fx::validate_graph(doc.graph(), library, "g.json").empty());
  doc.undo();
  EXPECT_EQ(doc.graph().exposed, (std::vector<std::string>{"ball.radius", "bulb.power"}));
}

// The ES dialect is really GLSL ES 3.00: what ES forbids and GL 4.5 allows is refused.
TEST(WebglTarget, ValidatesAsGlslEs300) {
  const std::string initialised =
      "#version 300 es\nprecision highp float;\nuniform float x = 1.0;\nout vec4 o;\nvoid main() { o = vec4(x); }\n";
  EXPECT_FALSE(fx::validate_glsl(initialised, fx::GlslDialect::Es300).ok);
  const std::string plain =
      "#version 300 es\nprecision highp float;\nuniform float x;\nout vec4 o;\nvoid main() { o = vec4(x); }\n";
  EXPECT_TRUE(fx::validate_glsl(plain, fx::GlslDialect::Es300).ok);
  const fx::TargetInfo& web = fx::target_info(fx::Target::Web);
  EXPECT_EQ(web.name, "webgl2");
  EXPECT_EQ(web.dialect, fx::GlslDialect::Es300);
  EXPECT_FALSE(web.bakes) << "sliders and the orbit set uniforms, never recompile";
  const fx::Graph g = fx::load_graph_file(kBulb, fx::NodeLibrary::builtin());
  const fx::GeneratedShader s = fx::generate_shader(g, fx::NodeLibrary::builtin(), {fx::Target::Web, false});
  EXPECT_NE(s.find_param("render", "camera_target"), nullptr);
  EXPECT_NE(s.find_param("bulb", "power"), nullptr);
  EXPECT_EQ(s.source.find(" = 8.0;"), std::string::npos) << "no uniform initialisers";
}

}  // namespace
