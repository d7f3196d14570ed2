// SPDX-License-Identifier: MIT
// The graph loader: every bad input gets one clear line (file, node id, JSON pointer, what is
// wrong and what was expected); good and migrated files load; huge graphs load without stack
// overflow or quadratic work.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "fx/codegen.h"
#include "fx/graph_io.h"

namespace {

namespace fs = std::filesystem;

const fx::NodeLibrary& library() {
  static const fx::NodeLibrary lib = fx::NodeLibrary::builtin();
  return lib;
}

std::string bad_file(const std::string& name) { return std::string(FX_TEST_DATA_DIR) + "/bad/" + name; }

std::vector<std::string> lines_of(const fx::InputError& e) {
  std::vector<std::string> out;
  for (const auto& d : e.diagnostics()) out.push_back(d.to_string());
  return out;
}

// The messages loading a file gives ({} when it loads).
std::vector<std::string> file_errors(const std::string& path) {
  try {
    fx::load_graph_file(path, library());
  } catch (const fx::InputError& e) {
    return lines_of(e);
  }
  return {};
}

std::vector<std::string> text_errors(const std::string& text, const std::string& name = "g.json") {
  try {
    fx::parse_graph(text, name, library());
  } catch (const fx::InputError& e) {
    return lines_of(e);
  }
  return {};
}

using Lines = std::vector<std::string>;

// A valid graph around the given nodes and links (JSON array bodies).
std::string graph_text(const std::string& nodes, const std::string& links, int version = 1) {
  return "{\"format\": \"fxplorer-graph\", \"version\": " + std::to_string(version) + ", \"nodes\": [" + nodes +
         "], \"links\": [" + links + "]}";
}

const char* const kBallAndRender = R"({"id": "ball", "type": "sphere"}, {"id": "render", "type": "render"})";
const char* const kBallToRender = R"({"from": "ball.out", "to": "render.scene"})";

TEST(GraphLoader, GoodGraphLoads) {
  fx::Graph g = fx::parse_graph(graph_text(kBallAndRender, kBallToRender), "g.json", library());
  ASSERT_EQ(g.nodes.size(), 2u);
  EXPECT_EQ(g.output, "render");  // the single output node, when "output" is left out
  ASSERT_EQ(g.links.size(), 1u);
  EXPECT_EQ(g.links[0], (fx::Link{{"ball", "out"}, {"render", "scene"}}));
}

TEST(GraphLoader, InvalidJsonNamesLineAndColumn) {
  const std::string f = bad_file("invalid_json.json");
  // A missing comma: the column is the start of the unexpected token.
  EXPECT_EQ(file_errors(f), Lines{f + ":6:37: invalid JSON: syntax error while parsing object - unexpected string "
                                      "literal; expected '}'; found \"params\""});
}

TEST(GraphLoader, InvalidJsonAtEndOfInputAndMisplacedBrackets) {
  EXPECT_EQ(text_errors("{\n  \"format\": \"fxplorer-graph\",\n"),
            Lines{"g.json:3:1: invalid JSON: syntax error while parsing object key - unexpected end of input; "
                  "expected string literal"});
  EXPECT_EQ(text_errors("{\"format\": \"fxplorer-graph\",\n \"nodes\": [1, 2}"),
            Lines{"g.json:2:16: invalid JSON: syntax error while parsing array - unexpected '}'; expected ']'"});
}

TEST(GraphLoader, NanTokenIsInvalidJson) {
  // JSON has no NaN: the literal is a syntax error at the N.
  const std::string f = bad_file("nan_token.json");
  EXPECT_EQ(file_errors(f), Lines{f + ":6:59: invalid JSON: syntax error while parsing value - invalid literal; "
                                      "last read: '\"radius\": N'"});
  EXPECT_EQ(text_errors(R"({"format": "fxplorer-graph", "version": 1, "nodes": [Infinity]})").size(), 1u);
}

TEST(GraphLoader, NumberBeyondDoubleIsNotFinite) {
  const std::string f = bad_file("not_finite.json");
  EXPECT_EQ(file_errors(f), Lines{f + ":6:59: node 'ball' at /nodes/0/params/radius: 1e999 is not a finite number "
                                      "(JSON numbers must fit a double)"});
}

TEST(GraphLoader, NonFiniteNumbersEverywhereAreEachReported) {
  std::string text = graph_text(
      R"({"id": "ball", "type": "sphere", "position": [0, -1e999]},
         {"id": "move", "type": "translate", "params": {"offset": [1, 2e400, 3]}},
         {"id": "render", "type": "render"})",
      R"({"from": "ball.out", "to": "move.in"}, {"from": "move.out", "to": "render.scene"})");
  EXPECT_EQ(text_errors(text),
            (Lines{"g.json:1:103: node 'ball' at /nodes/0/position/1: -1e999 is not a finite number (JSON numbers "
                   "must fit a double)",
                   "g.json:2:71: node 'move' at /nodes/1/params/offset/1: 2e400 is not a finite number (JSON numbers "
                   "must fit a double)"}));
}

TEST(GraphLoader, WrongFormat) {
  const std::string f = bad_file("wrong_format.json");
  EXPECT_EQ(file_errors(f), Lines{f + ": at /format: format is \"shadertoy-graph\", expected \"fxplorer-graph\": not "
                                      "an fxplorer graph file"});
  EXPECT_EQ(text_errors(R"({"version": 1, "nodes": []})"),
            Lines{"g.json: at /format: missing \"format\": expected \"fxplorer-graph\""});
}

TEST(GraphLoader, NewerVersionIsRefused) {
  const std::string f = bad_file("newer_version.json");
  EXPECT_EQ(file_errors(f), Lines{f + ": at /version: written by a newer fxplorer (format version 5); this build "
                                      "reads versions up to 4"});
  EXPECT_EQ(text_errors(R"({"format": "fxplorer-graph", "nodes": []})"),
            Lines{"g.json: at /version: missing \"version\" (this build writes version 4)"});
  EXPECT_EQ(text_errors(R"({"format": "fxplorer-graph", "version": "1", "nodes": []})"),
            Lines{"g.json: at /version: \"version\" must be a whole number, not \"1\""});
}

TEST(GraphLoader, VersionZeroIsMigrated) {
  // Version 0 spelled each link end as two fields; from_port defaulted to "out".
  std::string text = graph_text(
      R"({"id": "ball", "type": "sphere"}, {"id": "move", "type": "translate"}, {"id": "render", "type": "render"})",
      R"({"from_node": "ball", "to_node": "move", "to_port": "in"},
         {"from_node": "move", "from_port": "out", "to_node": "render", "to_port": "scene"})",
      0);
  fx::Graph g = fx::parse_graph(text, "old.json", library());
  ASSERT_EQ(g.links.size(), 2u);
  EXPECT_EQ(g.links[0], (fx::Link{{"ball", "out"}, {"move", "in"}}));
  EXPECT_EQ(g.links[1], (fx::Link{{"move", "out"}, {"render", "scene"}}));
  // Saved, it is a version 1 file.
  EXPECT_NE(fx::serialize_graph(g).find("\"version\": 1,"), std::string::npos);
  EXPECT_NO_THROW(fx::generate_shader(g, library()));
}

TEST(GraphLoader, VersionZeroWithBadFieldsIsReportedNotThrown) {
  std::string text = graph_text(kBallAndRender, R"({"from_node": 7, "to_node": "render", "to_port": "scene"})", 0);
  EXPECT_EQ(text_errors(text), Lines{"g.json: at /links/0/from: \"from\" must be a string \"node.port\""});
}

TEST(GraphLoader, UnknownNodeTypeSuggestsNearest) {
  const std::string f = bad_file("unknown_type.json");
  EXPECT_EQ(file_errors(f),
            Lines{f + ": node 'ball' at /nodes/0/type: unknown node type 'spehre' (did you mean 'sphere'?)"});
}

TEST(GraphLoader, UnknownParamSuggestsNearest) {
  const std::string f = bad_file("unknown_param.json");
  EXPECT_EQ(file_errors(f), Lines{f + ": node 'ball' at /nodes/0/params/raduis: unknown param 'raduis' of node type "
                                      "'sphere' (did you mean 'radius'?); expected radius"});
}

TEST(GraphLoader, WrongValueType) {
  const std::string f = bad_file("wrong_type.json");
  EXPECT_EQ(file_errors(f), Lines{f + ": node 'ball' at /nodes/0/params/radius: param 'radius': expected a number, "
                                      "not the string \"big\""});
  auto errors = text_errors(graph_text(
      R"({"id": "bulb", "type": "mandelbulb", "params": {"iterations": 2.5, "trap": "dots", "power": [8]}},
         {"id": "move", "type": "translate", "params": {"offset": [1, 2]}},
         {"id": "render", "type": "render", "params": {"camera_position": null}})",
      R"({"from": "bulb.out", "to": "move.in"}, {"from": "move.out", "to": "render.scene"})"));
  EXPECT_EQ(errors,
            (Lines{"g.json: node 'render' at /nodes/2/params/camera_position: param 'camera_position' must be a "
                   "number, bool, array of numbers or enum name, not null"}));
  errors = text_errors(graph_text(
      R"({"id": "bulb", "type": "mandelbulb", "params": {"iterations": 2.5, "trap": "dots", "power": [8]}},
         {"id": "move", "type": "translate", "params": {"offset": [1, 2]}},
         {"id": "render", "type": "render"})",
      R"({"from": "bulb.out", "to": "move.in"}, {"from": "move.out", "to": "render.scene"})"));
  EXPECT_EQ(errors,
            (Lines{"g.json: node 'bulb' at /nodes/0/params/iterations: param 'iterations': expected a whole number, "
                   "not the number 2.5",
                   "g.json: node 'bulb' at /nodes/0/params/power: param 'power': expected a number, not an array of "
                   "1 numbers",
                   "g.json: node 'bulb' at /nodes/0/params/trap: param 'trap': 'dots' is not an option; expected "
                   "axes, point, plane or shell",
                   "g.json: node 'move' at /nodes/1/params/offset: param 'offset': expected an array of 3 numbers, "
                   "not an array of 2 numbers"}));
}

TEST(GraphLoader, OutOfDeclaredRange) {
  const std::string f = bad_file("out_of_range.json");
  EXPECT_EQ(file_errors(f),
            Lines{f + ": node 'bulb' at /nodes/0/params/power: param 'power': 100.0 is out of range [1.0, 16.0]"});
}

TEST(GraphLoader, DuplicateIds) {
  const std::string f = bad_file("duplicate_ids.json");
  EXPECT_EQ(file_errors(f), Lines{f + ": node 'ball' at /nodes/1/id: duplicate id 'ball' (first used at /nodes/0)"});
}

TEST(GraphLoader, IdsThatAreNotIdentifierSafe) {
  const std::string f = bad_file("bad_id.json");
  // One line: the link to the badly named node is not reported as a link to a missing node.
  EXPECT_EQ(file_errors(f), Lines{f + ": node '3d-ball' at /nodes/0/id: id '3d-ball' is not identifier-safe (1-64 "
                                      "letters, digits or _, not starting with a digit)"});
  auto errors = text_errors(graph_text(
      R"({"id": "", "type": "sphere"}, {"id": "a__b;}void main(){", "type": "box"}, {"id": "render", "type": "render"})",
      ""));
  ASSERT_GE(errors.size(), 2u);
  EXPECT_EQ(errors[0],
            "g.json: at /nodes/0/id: id '' is not identifier-safe (1-64 letters, digits or _, not "
            "starting with a digit)");
  EXPECT_EQ(errors[1],
            "g.json: node 'a__b;}void main(){' at /nodes/1/id: id 'a__b;}void main(){' is not "
            "identifier-safe (1-64 letters, digits or _, not starting with a digit)");
  EXPECT_EQ(text_errors(graph_text(R"({"id": 3, "type": "sphere"})", "")).at(0),
            "g.json: at /nodes/0/id: \"id\" must be a string");
}

TEST(GraphLoader, LinksToMissingNodesAndPorts) {
  std::string f = bad_file("missing_node.json");
  EXPECT_EQ(file_errors(f), Lines{f + ": at /links/0/from: link from missing node 'ball'"});
  f = bad_file("missing_port.json");
  EXPECT_EQ(file_errors(f), Lines{f + ": node 'render' at /links/0/to: node type 'render' has no input or param "
                                      "'scnee' (did you mean 'scene'?)"});
  EXPECT_EQ(text_errors(graph_text(kBallAndRender, R"({"from": "ball.result", "to": "render.scene"})")),
            Lines{"g.json: node 'ball' at /links/0/from: node 'ball' has no output port 'result' (its output is "
                  "'out')"});
  EXPECT_EQ(text_errors(graph_text(kBallAndRender, R"({"from": "ball", "to": "render.scene"})")),
            Lines{"g.json: at /links/0/from: \"from\" must be a string \"node.port\""});
  EXPECT_EQ(text_errors(graph_text(kBallAndRender, R"({"from": "ball.out", "to": "nowhere.scene"})")),
            Lines{"g.json: at /links/0/to: link to missing node 'nowhere'"});
}

TEST(GraphLoader, TypeIncompatibleLinkNamesBothEnds) {
  const std::string f = bad_file("incompatible_link.json");
  EXPECT_EQ(file_errors(f), Lines{f + ": node 'render' at /links/1: cannot link ball.out (sdf) to render.color "
                                      "(color)"});
}

TEST(GraphLoader, InputWithTwoLinks) {
  const std::string f = bad_file("two_links.json");
  EXPECT_EQ(file_errors(f), Lines{f + ": node 'render' at /links/1: input render.scene has two links: /links/0 and "
                                      "/links/1"});
}

TEST(GraphLoader, CycleNamesItsNodes) {
  const std::string f = bad_file("cycle.json");
  EXPECT_EQ(file_errors(f), Lines{f + ": node 'a' at /nodes/1: cycle: a -> b -> both -> a"});
  // A node linked to itself.
  EXPECT_EQ(
      text_errors(graph_text(R"({"id": "loop", "type": "translate"}, {"id": "render", "type": "render"})",
                             R"({"from": "loop.out", "to": "loop.in"}, {"from": "loop.out", "to": "render.scene"})")),
      Lines{"g.json: node 'loop' at /nodes/0: cycle: loop -> loop"});
}

TEST(GraphLoader, NoOutputNode) {
  const std::string f = bad_file("no_output.json");
  EXPECT_EQ(file_errors(f), Lines{f + ": at /nodes: no output node: add a 'render' node and link the scene to it"});
  EXPECT_EQ(text_errors(graph_text(R"({"id": "r1", "type": "render"}, {"id": "r2", "type": "render"})", "")),
            Lines{"g.json: at /output: several output nodes (r1 and r2); name one in \"output\""});
  EXPECT_EQ(
      text_errors(
          R"({"format": "fxplorer-graph", "version": 1, "output": "ball", "nodes": [{"id": "ball", "type": "sphere"}]})"),
      Lines{"g.json: node 'ball' at /output: node 'ball' (sphere) is not an output node; use a 'render' node"});
}

TEST(GraphLoader, EmptyFile) {
  const std::string f = bad_file("empty.json");
  EXPECT_EQ(file_errors(f), Lines{f + ": file is empty: expected a JSON graph"});
  EXPECT_EQ(text_errors(" \n\t\r\n"), Lines{"g.json: file is empty: expected a JSON graph"});
  EXPECT_EQ(text_errors("[]"), Lines{"g.json: the top level must be a JSON object, not an array of 0"});
}

TEST(GraphLoader, MissingFileAndFolder) {
  const std::string missing = bad_file("does-not-exist.json");
  EXPECT_EQ(file_errors(missing), Lines{missing + ": no such file"});
  EXPECT_EQ(file_errors(FX_TEST_DATA_DIR), Lines{std::string(FX_TEST_DATA_DIR) + ": is a folder, not a graph file"});
}

TEST(GraphLoader, SeveralProblemsAreAllReported) {
  const std::string f = bad_file("several_problems.json");
  EXPECT_EQ(file_errors(f),
            (Lines{f + ": node 'ball' at /nodes/0/params/radius: param 'radius': -1.0 is out of range [0.001, 100.0]",
                   f + ": node 'bulb' at /nodes/1/type: unknown node type 'mandelblub' (did you mean 'mandelbulb'?)",
                   f + ": node 'ball' at /nodes/2/id: duplicate id 'ball' (first used at /nodes/0)",
                   f + ": at /links/1/from: link from missing node 'ghost'"}));
}

TEST(GraphLoader, StructuralProblemsAreAllReported) {
  auto errors = text_errors(
      R"({"format": "fxplorer-graph", "version": 1, "titel": "x", "author": 3, "nodes": [7, {"type": "sphere", "pos": [0, 0]},
          {"id": "r", "type": "render", "position": [1], "params": []}], "links": {}})");
  EXPECT_EQ(errors,
            (Lines{
                "g.json: at /titel: unknown field 'titel' (expected animation, author, description, exposed, format, "
                "generator, links, nodes, output, title or version)",
                "g.json: at /author: \"author\" must be a string",
                "g.json: at /nodes/0: a node must be an object with \"id\" and \"type\", not a number",
                "g.json: at /nodes/1/id: missing \"id\"",
                "g.json: at /nodes/1/pos: unknown field 'pos'",
                "g.json: node 'r' at /nodes/2/position: \"position\" must be an array of 2 finite numbers",
                "g.json: node 'r' at /nodes/2/params: \"params\" must be an object of name: value",
                "g.json: at /links: \"links\" must be an array",
            }));
}

TEST(GraphLoader, DeeplyNestedJsonIsRefusedWhileParsing) {
  // A hostile file: a value nested 300 000 arrays deep where a string belongs. The parser stops
  // at the 101st level (fx::kMaxJsonDepth), at its bracket, naming where it is.
  std::string deep(300'000, '[');
  deep += std::string(300'000, ']');
  EXPECT_EQ(text_errors("{\"format\": " + deep + ", \"version\": 1, \"nodes\": []}"),
            Lines{"g.json:1:111: at /format/0/0/0/0/0/0/0/...: arrays and objects nested more than 100 levels deep"});
  EXPECT_EQ(text_errors(graph_text("{\"id\": \"ball\", \"type\": \"sphere\", \"params\": {\"radius\": " + deep +
                                       "}}, {\"id\": \"render\", \"type\": \"render\"}",
                                   kBallToRender)),
            Lines{"g.json:1:204: at /nodes/0/params/radius/0/0/0/0/...: arrays and objects nested more than 100 levels "
                  "deep"});
  // 100 levels (the object holding "format" is the first) are still read, and reported as usual.
  std::string limit = std::string(99, '[') + std::string(99, ']');
  EXPECT_EQ(text_errors("{\"format\": " + limit + ", \"version\": 1, \"nodes\": []}"),
            Lines{"g.json: at /format: format is an array of 1, expected \"fxplorer-graph\": not an fxplorer graph "
                  "file"});
}

TEST(GraphLoader, FileOverTheSizeLimitIsRefusedUnread) {
  fs::path dir = fs::temp_directory_path() /
                 ("fx_loader_big_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()));
  fs::create_directories(dir);
  fs::path big = dir / "big.json";
  {
    std::ofstream out(big, std::ios::binary);
    out << "{";
  }
  fs::resize_file(big, fx::kMaxGraphFileBytes + 1024 * 1024);  // sparse: nothing is written to disk
  EXPECT_EQ(file_errors(big.string()), Lines{big.string() + ": file is 65 MiB; graph files are limited to 64 MiB"});
  fs::remove_all(dir);
  // The same limit holds for text given directly.
  std::string text(fx::kMaxGraphFileBytes + 1, ' ');
  EXPECT_EQ(text_errors(text), Lines{"g.json: file is 64 MiB; graph files are limited to 64 MiB"});
}

// sphere -> translate -> translate -> ... (depth translates) -> render.
std::string chain_text(int depth) {
  std::string nodes = R"({"id": "ball", "type": "sphere"})";
  std::string links;
  std::string prev = "ball";
  for (int i = 0; i < depth; ++i) {
    std::string id = "t" + std::to_string(i);
    nodes += ",\n{\"id\": \"" + id + "\", \"type\": \"translate\", \"params\": {\"offset\": [0.0001, 0, 0]}}";
    links += (links.empty() ? "" : ",\n") + std::string("{\"from\": \"") + prev + ".out\", \"to\": \"" + id + ".in\"}";
    prev = id;
  }
  nodes += R"(, {"id": "render", "type": "render"})";
  links += ",\n{\"from\": \"" + prev + ".out\", \"to\": \"render.scene\"}";
  return graph_text(nodes, links);
}

// A balanced tree of unions over `leaves` spheres: 2 * leaves nodes in all, with the render node.
std::string union_tree_text(int leaves) {
  std::string nodes, links;
  std::vector<std::string> level;
  for (int i = 0; i < leaves; ++i) {
    level.push_back("s" + std::to_string(i));
    nodes += (nodes.empty() ? "" : ",\n") + std::string("{\"id\": \"") + level.back() +
             "\", \"type\": \"sphere\", \"position\": [" + std::to_string(i) + ", 0]}";
  }
  int unions = 0;
  while (level.size() > 1) {
    std::vector<std::string> next;
    for (size_t i = 0; i + 1 < level.size(); i += 2) {
      std::string id = "u" + std::to_string(unions++);
      nodes += ",\n{\"id\": \"" + id + "\", \"type\": \"union\"}";
      links += (links.empty() ? "" : ",\n") + std::string("{\"from\": \"") + level[i] + ".out\", \"to\": \"" + id +
               ".a\"},\n{\"from\": \"" + level[i + 1] + ".out\", \"to\": \"" + id + ".b\"}";
      next.push_back(id);
    }
    if (level.size() % 2) next.push_back(level.back());
    level = std::move(next);
  }
  nodes += ",\n{\"id\": \"render\", \"type\": \"render\"}";
  links += ",\n{\"from\": \"" + level[0] + ".out\", \"to\": \"render.scene\"}";
  return graph_text(nodes, links);
}

TEST(GraphLoader, TenThousandDeepChainLoadsAndGenerates) {
  fx::Graph g = fx::parse_graph(chain_text(10'000), "chain.json", library());
  EXPECT_EQ(g.nodes.size(), 10'002u);
  fx::GeneratedShader shader = fx::generate_shader(g, library());
  EXPECT_EQ(shader.node_count, 10'002);
  EXPECT_NE(shader.source.find("// [t9999] translate"), std::string::npos);
  // A cycle closed at the far end of the chain is found and named, still without recursion.
  std::string text = chain_text(10'000);
  text.replace(text.find(R"({"from": "ball.out", "to": "t0.in"})"), 35, R"({"from": "t9999.out", "to": "t0.in"})");
  auto errors = text_errors(text);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_TRUE(errors[0].starts_with("g.json: node 't0' at /nodes/1: cycle: t0 -> t1 -> t2 -> "))
      << errors[0].substr(0, 200);
  EXPECT_TRUE(errors[0].ends_with("t9998 -> t9999 -> t0")) << errors[0].substr(errors[0].size() - 200);
}

TEST(GraphLoader, HundredThousandNodeGraphLoadsAndGenerates) {
  std::string text = union_tree_text(50'000);
  auto start = std::chrono::steady_clock::now();
  fx::Graph g = fx::parse_graph(text, "wide.json", library());
  EXPECT_EQ(g.nodes.size(), 100'000u);
  fx::GeneratedShader shader = fx::generate_shader(g, library());
  EXPECT_EQ(shader.node_count, 100'000);
  EXPECT_NE(shader.source.find("// [s49999] sphere"), std::string::npos);
  // Reported, not asserted (machines differ): it should be a few seconds at most.
  double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << "[          ] load + generate of 100 000 nodes: " << seconds << " s\n";
}

}  // namespace
