// SPDX-License-Identifier: MIT
// The node file parser: metadata, sections, placeholders, and the errors a node author sees.
#include <algorithm>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "fx/node_library.h"

namespace {

const char* const kGoodNode = R"(/* fxnode
{
  "name": "shell",
  "category": "primitive",
  "output": "sdf",
  "doc": "A hollow sphere.",
  "inputs": [{"name": "inner", "type": "sdf", "optional": true}],
  "params": [
    {"name": "radius", "type": "float", "default": 1.0, "min": 0.1, "max": 10.0, "doc": "Radius."},
    {"name": "mode", "type": "enum", "options": ["thin", "thick"], "default": "thick"}
  ]
}
*/
float fx_shell(vec3 p, float r) { return abs(length(p) - r); }

//--- instance
return Sdf(fx_shell(p, $radius), @inner(p).trap);
)";

std::string first_message(const fx::InputError& e) { return e.diagnostics().at(0).to_string(); }

TEST(NodeFileFormat, ParsesMetadataAndSections) {
  fx::NodeDef def = fx::parse_node_file(kGoodNode, "nodes/primitive/shell.glsl");
  EXPECT_EQ(def.name, "shell");
  EXPECT_EQ(def.category, "primitive");
  EXPECT_EQ(def.output, fx::PortType::Sdf);
  ASSERT_EQ(def.inputs.size(), 1u);
  EXPECT_TRUE(def.inputs[0].optional);
  ASSERT_EQ(def.params.size(), 2u);
  EXPECT_EQ(def.params[0].type, fx::ParamType::Float);
  EXPECT_EQ(std::get<double>(def.params[0].default_value), 1.0);
  EXPECT_EQ(def.params[1].options, (std::vector<std::string>{"thin", "thick"}));
  EXPECT_NE(def.library_glsl.find("float fx_shell"), std::string::npos);
  EXPECT_EQ(def.library_line, 13);  // library code starts right after "*/", on its line
  EXPECT_EQ(def.instance_glsl.find("return Sdf"), 0u);
  EXPECT_EQ(def.instance_line, 17);
}

TEST(NodeFileFormat, MissingMetadataBlockIsReported) {
  try {
    fx::parse_node_file("float f() { return 1.0; }\n//--- instance\n", "x.glsl");
    FAIL() << "expected an error";
  } catch (const fx::InputError& e) {
    EXPECT_EQ(first_message(e), "x.glsl:1: a node file must start with a '/* fxnode { ... } */' metadata block");
  }
}

TEST(NodeFileFormat, BadJsonNamesTheLine) {
  std::string text = "/* fxnode\n{\n  \"name\": \"x\",\n  \"category\" \"y\"\n}\n*/\n//--- instance\n";
  try {
    fx::parse_node_file(text, "bad.glsl");
    FAIL() << "expected an error";
  } catch (const fx::InputError& e) {
    EXPECT_EQ(e.diagnostics().at(0).line, 4);
    EXPECT_NE(first_message(e).find("invalid metadata JSON"), std::string::npos) << first_message(e);
  }
}

TEST(NodeFileFormat, DefaultOutsideRangeIsReported) {
  std::string text = kGoodNode;
  text.replace(text.find("\"default\": 1.0"), 14, "\"default\": 99.0");
  try {
    fx::parse_node_file(text, "shell.glsl");
    FAIL() << "expected an error";
  } catch (const fx::InputError& e) {
    EXPECT_NE(first_message(e).find("default of param 'radius': 99.0 is out of range [0.1, 10.0]"), std::string::npos)
        << first_message(e);
  }
}

TEST(NodeFileFormat, UnknownPlaceholderNamesItsLine) {
  std::string text = kGoodNode;
  text.replace(text.find("$radius"), 7, "$radios");
  try {
    fx::parse_node_file(text, "shell.glsl");
    FAIL() << "expected an error";
  } catch (const fx::InputError& e) {
    EXPECT_EQ(first_message(e),
              "shell.glsl:17: '$radios' is not a param of node type 'shell' (did you mean 'radius'?)");
  }
}

// A bound (codegen/bounds.cpp) names params and the bounds of sdf inputs, never a field call.
TEST(NodeFileFormat, BoundExpressionsAreChecked) {
  auto with_bound = [](const std::string& bound, const char* output = "sdf") {
    std::string text = kGoodNode;
    text.replace(text.find("\"output\": \"sdf\","), 16,
                 std::string("\"output\": \"") + output + "\", \"bound\": \"" + bound + "\",");
    return text;
  };
  const fx::NodeDef def = fx::parse_node_file(with_bound("fx_bound_grow(@inner.bound, $radius)"), "shell.glsl");
  EXPECT_EQ(def.bound_glsl, "fx_bound_grow(@inner.bound, $radius)");
  auto message = [](const std::string& text) {
    try {
      fx::parse_node_file(text, "shell.glsl");
    } catch (const fx::InputError& e) {
      return first_message(e);
    }
    return std::string("no error");
  };
  // The metadata's "output" (and the bound after it) stands on line 5 of kGoodNode.
  EXPECT_EQ(message(with_bound("@inner(p).trap")), "shell.glsl:5: '@inner' in a bound: write @inner.bound");
  EXPECT_EQ(message(with_bound("vec4($radios)")),
            "shell.glsl:5: '$radios' is not a param of node type 'shell' (did you mean 'radius'?)");
  EXPECT_EQ(message(with_bound("vec4(1.0)", "color")),
            "shell.glsl:5:31: at /bound: \"bound\" belongs to sdf and fold nodes only");
}

TEST(NodeFileFormat, MissingInstanceMarkerIsReported) {
  std::string text = kGoodNode;
  text.erase(text.find("//--- instance"), 14);
  EXPECT_THROW(fx::parse_node_file(text, "shell.glsl"), fx::InputError);
}

TEST(NodeFileFormat, UnknownTypesAreReported) {
  std::string text = kGoodNode;
  text.replace(text.find("\"type\": \"float\""), 15, "\"type\": \"double\"");
  try {
    fx::parse_node_file(text, "shell.glsl");
    FAIL() << "expected an error";
  } catch (const fx::InputError& e) {
    EXPECT_NE(first_message(e).find("unknown param type 'double'"), std::string::npos) << first_message(e);
  }
}

TEST(NodeLibrary, BuiltinLibraryLoadsWithoutProblems) {
  fx::NodeLibrary lib = fx::NodeLibrary::builtin();
  for (const auto& d : lib.problems()) ADD_FAILURE() << d.to_string();
  ASSERT_NE(lib.find("render"), nullptr);
  ASSERT_NE(lib.find("mandelbulb"), nullptr);
  EXPECT_EQ(lib.find("render")->output, fx::PortType::None);
  EXPECT_NE(lib.prelude().find("struct Sdf"), std::string::npos);
  EXPECT_EQ(lib.nearest("mandelbul"), "mandelbulb");
  EXPECT_EQ(lib.nearest("zzzzzzzzzzzz"), "");
}

}  // namespace

namespace {

// A user node folder with one good node, one that overrides a built-in, and one malformed file.
class UserNodeFolder : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = std::filesystem::temp_directory_path() / ("fx_user_nodes_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir / "mine");
    write("mine/shell.glsl", kGoodNode);
    std::string override_sphere = kGoodNode;
    override_sphere.replace(override_sphere.find("\"shell\""), 7, "\"sphere\"");
    write("mine/sphere.glsl", override_sphere);
    write("mine/broken.glsl",
          "/* fxnode\n{\"name\": \"broken\",\n \"output\": \"sdf\" \"doc\": \"x\"}\n*/\n//--- instance\n");
  }
  void TearDown() override { std::filesystem::remove_all(dir); }
  void write(const std::string& rel, const std::string& text) { std::ofstream(dir / rel) << text; }

  std::filesystem::path dir;
};

TEST_F(UserNodeFolder, AddsAndOverridesNodesAndSkipsAMalformedFile) {
  fx::NodeLibrary lib = fx::NodeLibrary::builtin();
  size_t builtin_count = lib.all().size();
  std::vector<fx::Diagnostic> problems;
  lib.add_directory(dir, problems);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0].file, (dir / "mine/broken.glsl").string());
  EXPECT_EQ(problems[0].line, 3) << problems[0].to_string();
  EXPECT_NE(lib.find("shell"), nullptr);
  EXPECT_EQ(lib.find("broken"), nullptr);
  EXPECT_EQ(lib.find("sphere")->category, "primitive");
  EXPECT_NE(lib.find("sphere")->library_glsl.find("fx_shell"), std::string::npos) << "the user file overrides";
  EXPECT_EQ(lib.all().size(), builtin_count + 1);
  EXPECT_NE(lib.find("mandelbulb"), nullptr) << "the rest of the library stays usable";
}

TEST_F(UserNodeFolder, RefusesAFileOverTheSizeLimitUnread) {
  const std::filesystem::path big = dir / "mine/huge.glsl";
  { std::ofstream(big) << "/* fxnode"; }
  std::filesystem::resize_file(big, fx::kMaxNodeFileBytes + 1);  // sparse: costs no disk
  fx::NodeLibrary lib = fx::NodeLibrary::builtin();
  std::vector<fx::Diagnostic> problems;
  lib.add_directory(dir, problems);
  ASSERT_EQ(problems.size(), 2u);  // the malformed file of the fixture, and this one
  const auto it =
      std::find_if(problems.begin(), problems.end(), [&](const fx::Diagnostic& d) { return d.file == big.string(); });
  ASSERT_NE(it, problems.end());
  EXPECT_EQ(it->message,
            "node file is " + std::to_string(fx::kMaxNodeFileBytes + 1) + " bytes; node files are limited to 1024 KiB");
  EXPECT_NE(lib.find("shell"), nullptr) << "the other files still load";
}

TEST_F(UserNodeFolder, MissingFolderIsReported) {
  fx::NodeLibrary lib = fx::NodeLibrary::builtin();
  std::vector<fx::Diagnostic> problems;
  lib.add_directory(dir / "nope", problems);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_NE(problems[0].to_string().find("node folder does not exist"), std::string::npos);
}

TEST_F(UserNodeFolder, CheckWarnsAboutTheFileAndExitsTwo) {
  std::string command = std::string(FX_BINARY) + " --nodes " + dir.string() + " check " + FX_SOURCE_DIR +
                        "/graphs/examples/mandelbulb.json 2>" + (dir / "err.txt").string() + " >/dev/null";
  int status = std::system(command.c_str());
  EXPECT_EQ(WEXITSTATUS(status), 2);
  std::ifstream err(dir / "err.txt");
  std::string line;
  std::getline(err, line);
  EXPECT_EQ(line.rfind("warning: " + (dir / "mine/broken.glsl").string() + ":3:18: invalid metadata JSON", 0), 0u)
      << line;
}

}  // namespace

namespace {

TEST(NodeFileFormat, SoftRangeAndLogScale) {
  std::string text = kGoodNode;
  const std::string range = "\"min\": 0.1, \"max\": 10.0,";
  text.replace(text.find(range), range.size(), range + " \"soft_min\": 0.5, \"soft_max\": 4.0, \"scale\": \"log\",");
  fx::NodeDef def = fx::parse_node_file(text, "shell.glsl");
  const fx::ParamDef& r = *def.find_param("radius");
  EXPECT_TRUE(r.has_soft_range);
  EXPECT_DOUBLE_EQ(r.soft_min, 0.5);
  EXPECT_DOUBLE_EQ(r.soft_max, 4.0);
  EXPECT_TRUE(r.logarithmic);
  EXPECT_FALSE(def.find_param("mode")->logarithmic);
  for (const auto& [bad, message] : std::vector<std::pair<std::string, std::string>>{
           {"\"soft_min\": 0.5, \"soft_max\": 40.0,", "soft_min < soft_max must lie within min and max"},
           {"\"soft_min\": 0.5,", "needs both \"soft_min\" and \"soft_max\""},
           {"\"scale\": \"cubic\",", "\"scale\" is \"linear\" or \"log\""}}) {
    std::string t = kGoodNode;
    t.replace(t.find(range), range.size(), range + " " + bad);
    try {
      fx::parse_node_file(t, "shell.glsl");
      ADD_FAILURE() << "expected an error for " << bad;
    } catch (const fx::InputError& e) {
      EXPECT_NE(first_message(e).find(message), std::string::npos) << first_message(e);
      EXPECT_NE(first_message(e).find("radius"), std::string::npos) << first_message(e);
    }
  }
}

}  // namespace
