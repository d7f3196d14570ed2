// SPDX-License-Identifier: MIT
// File > New's template and the shipped graphs opened as templates (editor/model/new_graph.h).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "fx/codegen.h"
#include "fx/graph_io.h"
#include "fx/graph_validation.h"
#include "model/new_graph.h"
#include "test_support.h"

namespace {

namespace fs = std::filesystem;
using namespace fx;

TEST(NewGraph, TheTemplateIsAValidSceneThatGeneratesAndRoundTrips) {
  const NodeLibrary& library = fx::test::builtin_library();
  const Graph g = editor::new_graph_template();
  EXPECT_TRUE(validate_graph(g, library).empty());
  const GeneratedShader shader = generate_shader(g, library);
  EXPECT_NE(shader.source.find("// [shape] sphere"), std::string::npos) << "the sphere reaches the shader";
  EXPECT_NE(shader.source.find("// [light] phong"), std::string::npos);
  const std::string text = serialize_graph(g);
  EXPECT_EQ(serialize_graph(parse_graph(text, "new.json", library)), text);
}

TEST(NewGraph, ShippedGraphsAreRecognisedByTheirRealPath) {
  const fs::path examples = fs::path(FX_SOURCE_DIR) / "graphs";
  EXPECT_TRUE(editor::is_shipped_graph(examples / "examples/mandelbulb.json", examples));
  EXPECT_TRUE(editor::is_shipped_graph(examples / "seed/../composed/menger-node.json", examples));
  EXPECT_FALSE(editor::is_shipped_graph(fs::path(FX_SOURCE_DIR) / "tests/viewer/connect.json", examples));
  EXPECT_FALSE(editor::is_shipped_graph(fs::path(FX_SOURCE_DIR) / "graphs-copy/x.json", examples))
      << "a sibling folder whose name starts the same is not inside";
  EXPECT_FALSE(editor::is_shipped_graph("", examples));
  EXPECT_FALSE(editor::is_shipped_graph(examples / "examples/mandelbulb.json", ""));
  // Through a symlink to the examples folder.
  const fs::path link = fs::temp_directory_path() / ("fx_shipped_link_" + std::to_string(::getpid()));
  fs::remove(link);
  fs::create_directory_symlink(examples, link);
  EXPECT_TRUE(editor::is_shipped_graph(link / "examples/mandelbulb.json", examples));
  fs::remove(link);
}

TEST(NewGraph, SaveAsSuggestsTheUsersGraphsFolder) {
  EXPECT_EQ(editor::suggested_save_path("/x/graphs/examples/mandelbulb.json", "/home/u/.local/share/fxplorer/graphs"),
            fs::path("/home/u/.local/share/fxplorer/graphs/mandelbulb.json"));
  EXPECT_EQ(editor::suggested_save_path("", "/d"), fs::path("/d/untitled.json"));
  EXPECT_EQ(editor::suggested_save_path("/x/a.json", ""), fs::path("a.json"));
}

}  // namespace
