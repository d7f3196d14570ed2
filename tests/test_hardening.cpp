// SPDX-License-Identifier: MIT
// Regression tests for the hostile inputs of issue 11, each with its minimised input: nesting
// that overflowed the stack, exceptions that escaped as nlohmann errors, undefined casts, paths
// that were quadratic, wrong positions, and the CLI's output of many or unexpected problems.
// Big inputs are generated here; speed is measured in docs/PERFORMANCE.md, not asserted.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "fx/codegen.h"
#include "fx/codegen_passes.h"
#include "fx/graph_io.h"
#include "fx/json_reader.h"
#include "fx/node_library.h"
#include "test_support.h"

namespace {

namespace fs = std::filesystem;
using Lines = std::vector<std::string>;

const fx::NodeLibrary& library() {
  static const fx::NodeLibrary lib = fx::NodeLibrary::builtin();
  return lib;
}

std::string data_file(const std::string& name) { return std::string(FX_TEST_DATA_DIR) + "/hardening/" + name; }

Lines lines_of(const fx::InputError& e) {
  Lines out;
  for (const auto& d : e.diagnostics()) out.push_back(d.to_string());
  return out;
}

Lines graph_errors(const std::string& text, const fx::NodeLibrary& lib = library()) {
  try {
    fx::parse_graph(text, "g.json", lib);
  } catch (const fx::InputError& e) {
    return lines_of(e);
  }
  return {};
}

Lines node_file_errors(const std::string& text, const std::string& path = "n.glsl") {
  try {
    fx::parse_node_file(text, path);
  } catch (const fx::InputError& e) {
    return lines_of(e);
  }
  return {};
}

std::string nested(size_t depth) { return std::string(depth, '[') + std::string(depth, ']'); }

std::string graph_text(const std::string& nodes, const std::string& links, int version = 1) {
  return "{\"format\": \"fxplorer-graph\", \"version\": " + std::to_string(version) + ", \"nodes\": [" + nodes +
         "], \"links\": [" + links + "]}";
}

const char* const kBallAndRender = R"({"id": "ball", "type": "sphere"}, {"id": "render", "type": "render"})";

// A user node with an int param that has no range: only its 32 bits bound it.
const char* const kCountNode = R"(/* fxnode
{"name": "count", "category": "value", "output": "float", "doc": "A whole number.",
 "params": [{"name": "n", "type": "int", "default": 1, "doc": "The number."}]}
*/
//--- instance
return float($n);
)";

// ---- 1. Nesting: refused while parsing, in every JSON reader

TEST(HardeningDepth, VersionZeroLinkNestedTwoHundredThousandDeepIsRefused) {
  // Was a SIGSEGV: migrate_v0_to_v1 copied the non-string link field recursively.
  const std::string text = graph_text(
      kBallAndRender, "{\"from_node\": " + nested(200'000) + ", \"to_node\": \"render\", \"to_port\": \"scene\"}", 0);
  EXPECT_EQ(graph_errors(text), Lines{"g.json:1:246: at /links/0/from_node/0/0/0/0/0/...: arrays and objects nested "
                                      "more than 100 levels deep"});
}

TEST(HardeningDepth, VersionZeroMigrationStillReportsWrongTypesAtTheNewField) {
  // Within the limit a wrong-typed field is moved, not copied, and reported where it now is.
  const std::string text = graph_text(
      kBallAndRender, "{\"from_node\": \"ball\", \"to_node\": " + nested(50) + ", \"to_port\": \"scene\"}", 0);
  EXPECT_EQ(graph_errors(text), Lines{"g.json: at /links/0/to: \"to\" must be a string \"node.port\""});
}

TEST(HardeningDepth, NodeFileMinNestedDeepIsReportedAndSkipped) {
  // Was a SIGSEGV: j.value("min", json()) copied the nested value (it also killed the viewer's node reload).
  const std::string text =
      "/* fxnode\n{\"name\": \"deep\", \"category\": \"c\", \"doc\": \"d\", \"output\": \"float\",\n"
      " \"params\": [{\"name\": \"a\", \"type\": \"float\", \"default\": 1, \"max\": 2, \"min\": " +
      nested(200'000) + "}]}\n*/\n//--- instance\nreturn $a;\n";
  EXPECT_EQ(
      node_file_errors(text, "deep.glsl"),
      Lines{"deep.glsl:3:172: at /params/0/min/0/0/0/0/0/...: arrays and objects nested more than 100 levels deep"});
}

TEST(HardeningDepth, BoundedReaderAcceptsTheLimitAndRefusesOneMore) {
  // The root is level 1: 100 brackets are accepted, the 101st is refused at its own position.
  EXPECT_TRUE(fx::parse_json_bounded(nested(fx::kMaxJsonDepth), "clip").is_array());
  try {
    fx::parse_json_bounded("{\"a\": [\n  " + nested(fx::kMaxJsonDepth) + "]}", "clip");
    FAIL() << "expected an error";
  } catch (const fx::InputError& e) {
    EXPECT_EQ(lines_of(e), Lines{"clip:2:101: at /a/0/0/0/0/0/0/0/...: arrays and objects nested more than 100 levels "
                                 "deep"});
  }
  // Brackets inside strings are text, not nesting.
  const std::string brackets = "\"" + std::string(1000, '[') + "\\\"" + std::string(1000, '{') + "\"";
  EXPECT_EQ(fx::parse_json_bounded("[" + brackets + "]", "clip")[0].get<std::string>().size(), 2001u);
}

TEST(HardeningDepth, BoundedReaderReportsSyntaxErrorsAndNonFiniteNumbersWithPositions) {
  try {
    fx::parse_json_bounded("{\"a\": 1,\n \"b\" 2}", "clip");
    FAIL() << "expected an error";
  } catch (const fx::InputError& e) {
    EXPECT_EQ(lines_of(e), Lines{"clip:2:6: invalid JSON: syntax error while parsing object separator - unexpected "
                                 "number literal; expected ':'; found 2"});
  }
  try {
    fx::parse_json_bounded("{\"a\": [1, 1e999]}", "clip");
    FAIL() << "expected an error";
  } catch (const fx::InputError& e) {
    EXPECT_EQ(lines_of(e), Lines{"clip:1:11: at /a/1: 1e999 is not a finite number (JSON numbers must fit a double)"});
  }
  // A megabyte-long unterminated string is quoted short.
  try {
    fx::parse_json_bounded("[\"" + std::string(1 << 20, 'x'), "clip");
    FAIL() << "expected an error";
  } catch (const fx::InputError& e) {
    ASSERT_EQ(e.diagnostics().size(), 1u);
    EXPECT_LT(e.diagnostics()[0].message.size(), 300u) << e.diagnostics()[0].message.substr(0, 300);
  }
}

// ---- 2. Node-file metadata of the wrong types: diagnostics for that file, never an escape

TEST(HardeningNodeFiles, InputThatIsNotAnObjectIsReported) {
  // Was [json.exception.type_error.306] from in.value(...), breaking the whole library load.
  const std::string path = data_file("input_not_an_object.glsl");
  const Lines errors = node_file_errors(fx::test::read_file_bytes(path), path);
  ASSERT_FALSE(errors.empty());
  EXPECT_EQ(errors.back(), path + ":1:21: at /inputs/0: must be an object with \"name\" and \"type\", not a number");
}

TEST(HardeningNodeFiles, FieldsOfTheWrongTypeAreEachReported) {
  // Was [json.exception.type_error.302] from j.value("doc", "") and in.value("optional", false).
  const std::string path = data_file("param_doc_not_a_string.glsl");
  EXPECT_EQ(node_file_errors(fx::test::read_file_bytes(path), path),
            (Lines{path + ":7:59: at /inputs/0/optional: \"optional\" must be true or false, not a string",
                   path + ":7:73: at /inputs/0/doc: \"doc\" must be a string, not a number",
                   path + ":8:73: at /params/0/doc: \"doc\" must be a string, not a number"}));
}

TEST(HardeningNodeFiles, OneBadFileIsSkippedAndTheRestOfTheFolderLoads) {
  const fs::path dir = fs::temp_directory_path() / ("fx_hardening_nodes_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  fs::copy_file(data_file("input_not_an_object.glsl"), dir / "a_bad.glsl");
  fs::copy_file(data_file("param_doc_not_a_string.glsl"), dir / "b_bad.glsl");
  std::ofstream(dir / "c_count.glsl") << kCountNode;
  fx::NodeLibrary lib = fx::NodeLibrary::builtin();
  std::vector<fx::Diagnostic> problems;
  ASSERT_NO_THROW(lib.add_directory(dir, problems));
  std::set<std::string> files;
  for (const auto& d : problems) files.insert(d.file);
  EXPECT_EQ(files, (std::set<std::string>{(dir / "a_bad.glsl").string(), (dir / "b_bad.glsl").string()}));
  EXPECT_NE(lib.find("count"), nullptr);
  EXPECT_EQ(lib.find("bad_doc"), nullptr);
  fs::remove_all(dir);
}

// ---- 3. Ints are 32-bit GLSL ints

fx::NodeLibrary library_with_count_node() {
  fx::NodeLibrary lib = fx::NodeLibrary::builtin();
  lib.add(fx::parse_node_file(kCountNode, "count.glsl"));
  return lib;
}

TEST(HardeningInts, IntParamBeyondThirtyTwoBitsIsRefused) {
  // Was undefined behaviour: 1e300 passed check_value and emit cast it to long long.
  const fx::NodeLibrary lib = library_with_count_node();
  const std::string nodes = R"({"id": "n", "type": "count", "params": {"n": 1e300}},
      {"id": "ball", "type": "sphere"}, {"id": "render", "type": "render"})";
  const std::string links = R"({"from": "n.out", "to": "ball.radius"}, {"from": "ball.out", "to": "render.scene"})";
  EXPECT_EQ(graph_errors(graph_text(nodes, links), lib),
            Lines{"g.json: node 'n' at /nodes/0/params/n: param 'n': 1e+300 does not fit a 32-bit int (GLSL int "
                  "params hold -2147483648 to 2147483647)"});
  // The limits themselves are fine, and an in-memory graph beyond them is refused by the generator.
  fx::Graph g = fx::parse_graph(
      graph_text(nodes, links).replace(graph_text(nodes, links).find("1e300"), 5, "-2147483648"), "g.json", lib);
  EXPECT_NE(fx::generate_shader(g, lib, {fx::Target::Glsl, true}).source.find("const int u_n_n = -2147483648;"),
            std::string::npos);
  g.find("n")->params["n"] = 2147483648.0;
  EXPECT_THROW(fx::generate_shader(g, lib), fx::InputError);
  g.find("n")->params["n"] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(fx::generate_shader(g, lib), fx::InputError);
}

TEST(HardeningInts, IntParamRangeBeyondThirtyTwoBitsIsRefusedInTheNodeFile) {
  std::string text = kCountNode;
  text.replace(text.find("\"default\": 1,"), 13, "\"default\": 1, \"min\": 0, \"max\": 1e12,");
  EXPECT_EQ(node_file_errors(text, "count.glsl"),
            Lines{"count.glsl:3:73: at /params/0/max: int param 'n' has a range beyond a 32-bit GLSL int"});
}

// ---- 4. Naming and hints stay linear

TEST(HardeningLinear, EightThousandCollidingIdsGetDistinctNames) {
  // Ids that differ only in their runs of '_' collapse to one GLSL base name, t_t_t_t_t_t_t. This
  // chain took 6 s when every node tried the suffixes from _2 up (docs/PERFORMANCE.md).
  std::vector<std::string> ids;
  for (int k = 0; k < 8000; ++k) {
    std::string id = "t";
    for (int gap = 0, code = k; gap < 6; ++gap, code /= 5) id += std::string(1 + code % 5, '_') + "t";
    ids.push_back(id);
  }
  const fx::Graph g = fx::test::translate_chain("sphere", ids);
  const fx::passes::GraphIndex index = fx::passes::index_graph(g, library());
  const std::vector<int> order = fx::passes::schedule(index, fx::passes::reachable_from_output(index));
  const std::vector<std::string> names = fx::passes::assign_names(index, order);
  // Every translate gets its own name: the first the base, the others base_2, base_3, ... in order.
  std::set<std::string> distinct;
  for (size_t i = 1; i <= ids.size(); ++i) {
    distinct.insert(names[i]);
    EXPECT_TRUE(names[i].starts_with("t_t_t_t_t_t_t")) << names[i];
  }
  EXPECT_EQ(distinct.size(), ids.size());
  EXPECT_EQ(names[1], "t_t_t_t_t_t_t");
  EXPECT_EQ(names[2], "t_t_t_t_t_t_t_2");
  EXPECT_EQ(names[ids.size()], "t_t_t_t_t_t_t_8000");
}

TEST(HardeningLinear, NamesStillAvoidUniformCollisionsAcrossBases) {
  // "a" with param "b_radius" and "a_b" with param "radius" would both make u_a_b_radius; the
  // suffix search, resumed or not, must still see the uniforms.
  fx::NodeLibrary lib = fx::NodeLibrary::builtin();
  fx::NodeDef def = fx::parse_node_file(R"(/* fxnode
{"name": "pair", "category": "primitive", "output": "sdf", "doc": "d",
 "params": [{"name": "b_radius", "type": "float", "default": 1.0}]}
*/
//--- instance
return Sdf(length(p) - $b_radius, fx_trap_init());
)",
                                        "pair.glsl");
  lib.add(def);
  fx::Graph g;
  g.nodes = {{"a", "pair", {}, {0, 0}},  {"a_b", "sphere", {}, {0, 0}}, {"a__b", "sphere", {}, {0, 0}},
             {"u", "union", {}, {0, 0}}, {"v", "union", {}, {0, 0}},    {"render", "render", {}, {0, 0}}};
  g.links = {{{"a", "out"}, {"u", "a"}},
             {{"a_b", "out"}, {"u", "b"}},
             {{"u", "out"}, {"v", "a"}},
             {{"a__b", "out"}, {"v", "b"}},
             {{"v", "out"}, {"render", "scene"}}};
  g.output = "render";
  const fx::GeneratedShader shader = fx::generate_shader(g, lib);
  std::set<std::string> uniforms;
  for (const auto& p : shader.params) EXPECT_TRUE(uniforms.insert(p.uniform).second) << p.uniform;
  EXPECT_TRUE(uniforms.count("u_a_b_radius"));
  EXPECT_TRUE(uniforms.count("u_a_b_2_radius"));
  EXPECT_TRUE(uniforms.count("u_a_b_3_radius"));
}

TEST(HardeningLinear, LongUnknownTypesGetNoHintAndTypos) {
  // 8 000 nodes with 1 000-character unknown types: an 8 MB file that took 11 s computing edit
  // distances against every node type. Names longer than any real one now get no hint.
  std::string nodes = R"({"id": "bulb", "type": "mandelblub"}, )";
  for (int i = 0; i < 8000; ++i)
    nodes += "{\"id\": \"n" + std::to_string(i) + "\", \"type\": \"" + std::string(1000, 'a' + i % 26) + "\"}, ";
  nodes += R"({"id": "render", "type": "render"})";
  try {
    fx::parse_graph(graph_text(nodes, R"({"from": "bulb.out", "to": "render.scene"})"), "g.json", library());
    FAIL() << "expected an error";
  } catch (const fx::InputError& e) {
    ASSERT_EQ(e.diagnostics().size(), fx::kMaxDiagnostics);
    EXPECT_EQ(e.omitted(), 8001u - fx::kMaxDiagnostics);
    EXPECT_EQ(e.diagnostics()[0].to_string(),
              "g.json: node 'bulb' at /nodes/0/type: unknown node type 'mandelblub' (did you mean 'mandelbulb'?)");
    EXPECT_EQ(e.diagnostics()[1].to_string(),
              "g.json: node 'n0' at /nodes/1/type: unknown node type '" + std::string(1000, 'a') + "'");
  }
}

TEST(HardeningLinear, HintsWithinTheBandAreTheSameAsBefore) {
  // The banded distance finds the same nearest names: a swap, a missing letter, a far miss.
  EXPECT_EQ(graph_errors(graph_text(R"({"id": "b", "type": "mandelbox"}, {"id": "render", "type": "rendr"})", "")),
            (Lines{"g.json: node 'render' at /nodes/1/type: unknown node type 'rendr' (did you mean 'render'?)",
                   "g.json: at /nodes: no output node: add a 'render' node and link the scene to it"}));
  EXPECT_EQ(graph_errors(graph_text(R"({"id": "b", "type": "qqqqqqqqqqqq"}, {"id": "render", "type": "render"})",
                                    R"({"from": "b.out", "to": "render.scene"})")),
            Lines{"g.json: node 'b' at /nodes/0/type: unknown node type 'qqqqqqqqqqqq'"});
  EXPECT_EQ(graph_errors(graph_text(
                R"({"id": "b", "type": "sphere", "params": {"raduis": 1}}, {"id": "render", "type": "render"})",
                R"({"from": "b.out", "to": "render.scene"})")),
            Lines{"g.json: node 'b' at /nodes/0/params/raduis: unknown param 'raduis' of node type 'sphere' (did you "
                  "mean 'radius'?); expected radius"});
}

// ---- 5. Positions of non-finite numbers; 9. reported together with semantic problems

TEST(HardeningNonFinite, SecondNumberOnALineKeepsItsColumnAndNode) {
  // Was: the second number's column counted on text already rewritten, and its node id lost.
  const std::string path = data_file("two_non_finite_on_a_line.json");
  try {
    fx::load_graph_file(path, library());
    FAIL() << "expected an error";
  } catch (const fx::InputError& e) {
    const std::string tail = " is not a finite number (JSON numbers must fit a double)";
    EXPECT_EQ(lines_of(e), (Lines{path + ":2:58: node 'ball' at /nodes/0/position/0: 1e999" + tail,
                                  path + ":2:65: node 'ball' at /nodes/0/position/1: -2e999" + tail,
                                  path + ":3:70: node 'move' at /nodes/1/params/offset/0: 1e400" + tail,
                                  path + ":3:80: node 'move' at /nodes/1/params/offset/2: 3e400" + tail}));
  }
}

TEST(HardeningNonFinite, SemanticProblemsAreReportedInTheSameRun) {
  EXPECT_EQ(
      graph_errors(
          graph_text(R"({"id": "ball", "type": "sphere", "params": {"radius": 1e999}},
                                       {"id": "bulb", "type": "mandelblub"}, {"id": "render", "type": "render"})",
                     R"({"from": "ball.out", "to": "render.scene"}, {"from": "ghost.out", "to": "render.light"})")),
      (Lines{"g.json:1:108: node 'ball' at /nodes/0/params/radius: 1e999 is not a finite number (JSON numbers must "
             "fit a double)",
             "g.json: node 'bulb' at /nodes/1/type: unknown node type 'mandelblub' (did you mean 'mandelbulb'?)",
             "g.json: at /links/1/from: link from missing node 'ghost'"}));
  // A non-finite number where the graph's structure is (a node itself) still stops there.
  EXPECT_EQ(graph_errors(graph_text(R"(1e999, {"id": "render", "type": "rendr"})", "")),
            Lines{"g.json:1:54: at /nodes/0: 1e999 is not a finite number (JSON numbers must fit a double)"});
}

TEST(HardeningNonFinite, LongMultibyteStringsAreCutBetweenCharacters) {
  // Was [json.exception.type_error.316]: the quoted format was cut inside a two-byte character.
  const std::string path = data_file("long_multibyte_format.json");
  try {
    fx::load_graph_file(path, library());
    FAIL() << "expected an error";
  } catch (const fx::InputError& e) {
    std::string e40;
    for (int i = 0; i < 19; ++i) e40 += "\u00e9";
    EXPECT_EQ(lines_of(e), Lines{path + ": at /format: format is \"a" + e40 +
                                 "...\", expected \"fxplorer-graph\": "
                                 "not an fxplorer graph file"});
  }
}

// ---- 6. In-memory graphs with an empty link end

TEST(HardeningInMemory, EmptyLinkEndpointIsAnInputError) {
  // Was std::out_of_range from index_graph: validation skipped such links as "reported by the reader".
  fx::Graph g;
  g.nodes = {{"ball", "sphere", {}, {0, 0}}, {"render", "render", {}, {0, 0}}};
  g.links = {{{"ball", "out"}, {"render", "scene"}}, {{"", ""}, {"render", "light"}}};
  g.output = "render";
  try {
    fx::generate_shader(g, library());
    FAIL() << "expected an error";
  } catch (const fx::InputError& e) {
    EXPECT_EQ(lines_of(e), Lines{"at /links/1/from: \"from\" must be a string \"node.port\""});
  }
}

// ---- 7. Problems are kept up to a cap and counted beyond it

TEST(HardeningCaps, AMillionBadNodesKeepAThousandProblemsAndCountTheRest) {
  // A 2 MB array of numbers where nodes belong: each used to keep its own diagnostic (14 s and
  // 900 MB in `fxplorer check`).
  std::string nodes = "1";
  for (int i = 1; i < 1'000'000; ++i) nodes += ",1";
  try {
    fx::parse_graph(graph_text(nodes, ""), "g.json", library());
    FAIL() << "expected an error";
  } catch (const fx::InputError& e) {
    ASSERT_EQ(e.diagnostics().size(), fx::kMaxDiagnostics);
    EXPECT_EQ(e.omitted(), 1'000'000u - fx::kMaxDiagnostics);
    EXPECT_EQ(e.diagnostics().back().to_string(),
              "g.json: at /nodes/999: a node must be an object with \"id\" and \"type\", not a number");
    EXPECT_TRUE(std::string(e.what()).ends_with("\n... and 999000 more problems"));
  }
  // The semantic checks are capped the same way: a thousand unknown types and one more.
  std::string unknown;
  for (int i = 0; i < 1001; ++i)
    unknown += (i ? ", " : "") + std::string("{\"id\": \"n") + std::to_string(i) + "\", \"type\": \"nope\"}";
  try {
    fx::parse_graph(graph_text(unknown, ""), "g.json", library());
    FAIL() << "expected an error";
  } catch (const fx::InputError& e) {
    EXPECT_EQ(e.diagnostics().size(), fx::kMaxDiagnostics);
    EXPECT_EQ(e.omitted(), 2u);  // the last unknown type and "no output node"
  }
}

// ---- 7, 8. The CLI: a cap per file, one line each, never a raw library exception

struct CliRun {
  int code = -1;
  std::string err;
};

CliRun fxplorer(const std::string& args) {
  const fs::path err = fs::temp_directory_path() / ("fx_hardening_err_" + std::to_string(::getpid()));
  const std::string line = std::string(FX_BINARY) + " " + args + " >/dev/null 2>" + err.string() + " </dev/null";
  const int status = std::system(line.c_str());
  CliRun r{WIFEXITED(status) ? WEXITSTATUS(status) : -1, fx::test::read_file_bytes(err)};
  fs::remove(err);
  return r;
}

Lines split_lines(const std::string& text) {
  Lines out;
  std::stringstream s(text);
  for (std::string line; std::getline(s, line);) out.push_back(line);
  return out;
}

class HardeningCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           (std::string("fx_hardening_") + ::testing::UnitTest::GetInstance()->current_test_info()->name() + "_" +
            std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name, std::ios::binary) << text;
    return (dir_ / name).string();
  }
  fs::path dir_;
};

TEST_F(HardeningCli, AtMostFiftyProblemsPerFileThenACount) {
  std::string nodes;
  for (int i = 0; i < 120; ++i)
    nodes += (i ? ", " : "") + std::string("{\"id\": \"n") + std::to_string(i) + "\", \"type\": \"nope\"}";
  const std::string file = write("many.json", graph_text(nodes, ""));
  const CliRun r = fxplorer("check " + file);
  EXPECT_EQ(r.code, 2);
  const Lines lines = split_lines(r.err);
  ASSERT_EQ(lines.size(), 51u) << r.err.substr(0, 2000);
  EXPECT_EQ(lines[0], file + ": node 'n0' at /nodes/0/type: unknown node type 'nope'");
  EXPECT_EQ(lines[49], file + ": node 'n49' at /nodes/49/type: unknown node type 'nope'");
  // 120 unknown types and "no output node".
  EXPECT_EQ(lines[50], file + ": ... and 71 more problems in " + file);
}

TEST_F(HardeningCli, BadNodeFilesAreWarningsNamingTheFileNeverRawExceptions) {
  // Was "fxplorer: [json.exception.type_error.306] cannot use value() with number", exit 1.
  fs::create_directories(dir_ / "nodes");
  fs::copy_file(data_file("input_not_an_object.glsl"), dir_ / "nodes" / "bad.glsl");
  const CliRun r =
      fxplorer("--nodes " + (dir_ / "nodes").string() + " check " + FX_SOURCE_DIR + "/graphs/examples/mandelbulb.json");
  EXPECT_EQ(r.code, 2);  // check counts a skipped node file as a problem
  EXPECT_EQ(r.err.find("json.exception"), std::string::npos) << r.err;
  const Lines lines = split_lines(r.err);
  ASSERT_FALSE(lines.empty());
  for (const auto& line : lines)
    EXPECT_TRUE(line.starts_with("warning: " + (dir_ / "nodes" / "bad.glsl").string() + ":1:")) << line;
  // Each at the value it is about: the object missing its fields, the entry that is not an object.
  EXPECT_EQ(lines.front(),
            "warning: " + (dir_ / "nodes" / "bad.glsl").string() + ":1:10: missing \"name\" (node file skipped)");
  EXPECT_EQ(lines.back(),
            "warning: " + (dir_ / "nodes" / "bad.glsl").string() +
                ":1:21: at /inputs/0: must be an object with \"name\" and \"type\", not a number (node file skipped)");
}

TEST_F(HardeningCli, NamesWithNewlinesStayOnOneLine) {
  const std::string file =
      write("nl.json", graph_text(R"({"id": "ball", "type": "sphere", "a\nb": 1}, {"id": "render", "type": "render"})",
                                  R"({"from": "ball.out", "to": "render.scene"})"));
  const CliRun r = fxplorer("check " + file);
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(split_lines(r.err), Lines{file + ": node 'ball' at /nodes/0/a\\nb: unknown field 'a\\nb'"});
}

TEST_F(HardeningCli, UnconnectedInputsNameTheFileInCompile) {
  // The generator's passes know nodes, not files; the command names its graph.
  const std::string file =
      write("open.json", graph_text(R"({"id": "move", "type": "translate"}, {"id": "render", "type": "render"})",
                                    R"({"from": "move.out", "to": "render.scene"})"));
  const CliRun r = fxplorer("compile " + file + " -o " + (dir_ / "out.frag").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(split_lines(r.err), Lines{file + ": node 'move' at /nodes/0: required input 'in' (sdf) of node type "
                                             "'translate' is not connected"});
  EXPECT_FALSE(fs::exists(dir_ / "out.frag"));
}

}  // namespace
