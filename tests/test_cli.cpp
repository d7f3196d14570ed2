// SPDX-License-Identifier: MIT
// The fxplorer executable: exit codes (0 ok, 2 bad input or usage), messages on stderr and
// nothing on stdout for bad input, compile output that Debian's glslangValidator accepts as a
// file, and no file left behind on failure.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "fx/glsl_validator.h"
#include "fx/graph_io.h"
#include "fx/node_library.h"
#include "test_support.h"

namespace {

namespace fs = std::filesystem;

std::string quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream s(text);
  for (std::string line; std::getline(s, line);) out.push_back(line);
  return out;
}

std::string bad_file(const std::string& name) { return std::string(FX_TEST_DATA_DIR) + "/bad/" + name; }

struct Result {
  int code = -1;
  std::string out, err;
};

// Each test gets an empty folder as the working directory of the commands it runs.
class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / (std::string("fx_cli_") + info->name() + "_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "work");
  }
  void TearDown() override { fs::remove_all(dir_); }

  // Runs a shell command line in work/, capturing stdout and stderr in files beside it.
  Result shell(const std::string& command) {
    const fs::path out = dir_ / "stdout", err = dir_ / "stderr";
    const std::string line = "cd " + quoted((dir_ / "work").string()) + " && " + command + " >" + quoted(out.string()) +
                             " 2>" + quoted(err.string()) + " </dev/null";
    int status = std::system(line.c_str());
    Result r;
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.out = fx::test::read_file_bytes(out);
    r.err = fx::test::read_file_bytes(err);
    return r;
  }
  Result fxplorer(const std::string& args) { return shell(quoted(FX_BINARY) + " " + args); }

  std::vector<std::string> files_in_work() const {
    std::vector<std::string> out;
    for (const auto& e : fs::directory_iterator(dir_ / "work")) out.push_back(e.path().filename().string());
    std::sort(out.begin(), out.end());
    return out;
  }

  fs::path dir_;
};

TEST_F(Cli, CheckAcceptsEveryExampleGraph) {
  std::string args = "check";
  auto graphs = fx::test::example_graph_files();
  ASSERT_FALSE(graphs.empty());
  for (const auto& g : graphs) args += " " + quoted(g.string());
  Result r = fxplorer(args);
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  auto out = lines(r.out);
  ASSERT_EQ(out.size(), graphs.size()) << r.out;
  for (size_t i = 0; i < graphs.size(); ++i) EXPECT_TRUE(out[i].starts_with(graphs[i].string() + ": ok (")) << out[i];
  // --quiet prints nothing when all is well.
  r = fxplorer("check -q " + quoted(graphs[0].string()));
  EXPECT_EQ(r.code, 0);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err, "");
}

// Each bad graph file and the first line check prints for it on stderr.
const std::vector<std::pair<std::string, std::string>> kBadFiles{
    {"invalid_json.json",
     ":6:37: invalid JSON: syntax error while parsing object - unexpected string literal; "
     "expected '}'; found \"params\""},
    {"nan_token.json",
     ":6:59: invalid JSON: syntax error while parsing value - invalid literal; last read: "
     "'\"radius\": N'"},
    {"not_finite.json",
     ":6:59: node 'ball' at /nodes/0/params/radius: 1e999 is not a finite number (JSON numbers "
     "must fit a double)"},
    {"wrong_format.json",
     ": at /format: format is \"shadertoy-graph\", expected \"fxplorer-graph\": not an fxplorer "
     "graph file"},
    {"newer_version.json",
     ": at /version: written by a newer fxplorer (format version 5); this build reads versions "
     "up to 4"},
    {"unknown_type.json", ": node 'ball' at /nodes/0/type: unknown node type 'spehre' (did you mean 'sphere'?)"},
    {"unknown_param.json",
     ": node 'ball' at /nodes/0/params/raduis: unknown param 'raduis' of node type 'sphere' "
     "(did you mean 'radius'?); expected radius"},
    {"wrong_type.json",
     ": node 'ball' at /nodes/0/params/radius: param 'radius': expected a number, not the string "
     "\"big\""},
    {"out_of_range.json", ": node 'bulb' at /nodes/0/params/power: param 'power': 100.0 is out of range [1.0, 16.0]"},
    {"duplicate_ids.json", ": node 'ball' at /nodes/1/id: duplicate id 'ball' (first used at /nodes/0)"},
    {"bad_id.json",
     ": node '3d-ball' at /nodes/0/id: id '3d-ball' is not identifier-safe (1-64 letters, digits or "
     "_, not starting with a digit)"},
    {"missing_node.json", ": at /links/0/from: link from missing node 'ball'"},
    {"missing_port.json",
     ": node 'render' at /links/0/to: node type 'render' has no input or param 'scnee' (did you "
     "mean 'scene'?)"},
    {"incompatible_link.json", ": node 'render' at /links/1: cannot link ball.out (sdf) to render.color (color)"},
    {"two_links.json", ": node 'render' at /links/1: input render.scene has two links: /links/0 and /links/1"},
    {"cycle.json", ": node 'a' at /nodes/1: cycle: a -> b -> both -> a"},
    {"no_output.json", ": at /nodes: no output node: add a 'render' node and link the scene to it"},
    {"empty.json", ": file is empty: expected a JSON graph"},
    {"several_problems.json",
     ": node 'ball' at /nodes/0/params/radius: param 'radius': -1.0 is out of range [0.001, "
     "100.0]"},
};

TEST_F(Cli, CheckRefusesEachBadGraphWithItsMessage) {
  // Every file in tests/data/bad has its case here.
  std::vector<std::string> on_disk, in_table;
  for (const auto& e : fs::directory_iterator(std::string(FX_TEST_DATA_DIR) + "/bad"))
    on_disk.push_back(e.path().filename().string());
  for (const auto& [name, _] : kBadFiles) in_table.push_back(name);
  std::sort(on_disk.begin(), on_disk.end());
  std::sort(in_table.begin(), in_table.end());
  EXPECT_EQ(on_disk, in_table);

  // All in one run (a process start is slow on a busy machine): exit 2, nothing on stdout (no
  // file passed), and each file's problems on stderr, one line each, in the order given.
  std::string args = "check";
  for (const auto& [name, _] : kBadFiles) args += " " + quoted(bad_file(name));
  Result r = fxplorer(args);
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.out, "");
  auto err = lines(r.err);
  size_t next = 0;
  for (const auto& [name, message] : kBadFiles) {
    SCOPED_TRACE(name);
    const std::string file = bad_file(name);
    ASSERT_LT(next, err.size());
    EXPECT_EQ(err[next], file + message);
    size_t count = 0;
    while (next < err.size() && err[next].starts_with(file + ":")) ++next, ++count;
    EXPECT_EQ(count, name == "several_problems.json" ? 4u : 1u);
  }
  EXPECT_EQ(next, err.size()) << r.err;
  // And one at a time, for a few.
  for (const char* name : {"invalid_json.json", "cycle.json", "empty.json"}) {
    SCOPED_TRACE(name);
    r = fxplorer("check " + quoted(bad_file(name)));
    EXPECT_EQ(r.code, 2);
    EXPECT_EQ(r.out, "");
    EXPECT_EQ(lines(r.err).size(), 1u) << r.err;
  }
}

TEST_F(Cli, CheckWithGoodAndBadFilesReportsBothAndExits2) {
  const std::string good = std::string(FX_SOURCE_DIR) + "/graphs/examples/mandelbulb.json";
  Result r = fxplorer("check " + quoted(good) + " " + quoted(bad_file("cycle.json")) + " missing.json");
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(r.out.starts_with(good + ": ok (")) << r.out;
  // It names the targets it validated: every exported one, the web page's included.
  EXPECT_NE(r.out.find("glsl, shadertoy, webgl2 valid"), std::string::npos) << r.out;
  EXPECT_EQ(lines(r.err), (std::vector<std::string>{bad_file("cycle.json") + ": node 'a' at /nodes/1: cycle: a -> "
                                                                             "b -> both -> a",
                                                    "missing.json: no such file"}));
}

TEST_F(Cli, CheckRefusesAFileOverTheSizeLimit) {
  const fs::path big = dir_ / "work" / "big.json";
  { std::ofstream(big) << "{"; }
  fs::resize_file(big, fx::kMaxGraphFileBytes + 36 * 1024 * 1024);  // 100 MiB, sparse
  Result r = fxplorer("check big.json");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err, "big.json: file is 100 MiB; graph files are limited to 64 MiB\n");
}

// glslangValidator's verdict on a file (exit code 0 = accepted), with its output on failure.
testing::AssertionResult glslang_accepts(const fs::path& file) {
  const std::string log = file.string() + ".log";
  const std::string cmd = "glslangValidator -S frag " + quoted(file.string()) + " >" + quoted(log) + " 2>&1";
  int status = std::system(cmd.c_str());
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return testing::AssertionSuccess();
  return testing::AssertionFailure() << "glslangValidator refused " << file.string() << ":\n"
                                     << fx::test::read_file_bytes(log);
}

bool have_glslang_validator() { return std::system("command -v glslangValidator >/dev/null 2>&1") == 0; }

TEST_F(Cli, CompiledShadersPassGlslangValidatorAsFiles) {
  if (!have_glslang_validator()) GTEST_SKIP() << "glslangValidator not installed (Debian: glslang-tools)";
  // graphs/examples, and the first graph of each other folder (every graph is validated for both
  // targets in-process by check; this proves the written files stand alone).
  std::vector<fs::path> graphs;
  std::set<fs::path> folders;
  for (const fs::path& g : fx::test::example_graph_files())
    if (g.parent_path().filename() == "examples" || folders.insert(g.parent_path()).second) graphs.push_back(g);
  int n = 0;
  for (const fs::path& graph : graphs) {
    SCOPED_TRACE(graph.string());
    const std::string name = "g" + std::to_string(n++);
    // GL 4.5 core with uniforms.
    Result r = fxplorer("compile " + quoted(graph.string()) + " -o " + name + ".frag");
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(r.out, "");
    const fs::path glsl = dir_ / "work" / (name + ".frag");
    ASSERT_TRUE(fs::exists(glsl));
    EXPECT_TRUE(fx::test::read_file_bytes(glsl).starts_with("#version 450 core"));
    EXPECT_TRUE(glslang_accepts(glsl));
    if (graph.filename() == "mandelbulb.json") {  // baked once: the same emitter with constants
      r = fxplorer("compile " + quoted(graph.string()) + " --bake -o " + name + ".baked.frag");
      ASSERT_EQ(r.code, 0) << r.err;
      EXPECT_TRUE(glslang_accepts(dir_ / "work" / (name + ".baked.frag")));
    }
    // Shadertoy: a mainImage body, validated wrapped the way Shadertoy wraps it.
    r = fxplorer("compile " + quoted(graph.string()) + " --target shadertoy -o " + name + ".shadertoy.glsl");
    ASSERT_EQ(r.code, 0) << r.err;
    const std::string body = fx::test::read_file_bytes(dir_ / "work" / (name + ".shadertoy.glsl"));
    EXPECT_NE(body.find("void mainImage(out vec4"), std::string::npos);
    EXPECT_EQ(body.find("#version"), std::string::npos);
    const fs::path wrapped = dir_ / "work" / (name + ".shadertoy.frag");
    { std::ofstream(wrapped, std::ios::binary) << fx::wrap_shadertoy(body); }
    EXPECT_TRUE(glslang_accepts(wrapped));
  }
}

TEST_F(Cli, CompileToStdoutIsTheSameAsToAFile) {
  const std::string graph = quoted(std::string(FX_SOURCE_DIR) + "/graphs/examples/mandelbulb.json");
  Result to_file = fxplorer("compile " + graph + " -o out.frag");
  ASSERT_EQ(to_file.code, 0) << to_file.err;
  Result to_stdout = fxplorer("compile " + graph + " -o -");
  ASSERT_EQ(to_stdout.code, 0) << to_stdout.err;
  EXPECT_EQ(to_stdout.out, fx::test::read_file_bytes(dir_ / "work" / "out.frag"));
  Result plain = fxplorer("compile " + graph);
  EXPECT_EQ(plain.out, to_stdout.out);
  EXPECT_EQ(files_in_work(), std::vector<std::string>{"out.frag"});  // no temporary file left
}

TEST_F(Cli, CompileOfABadGraphExits2AndWritesNothing) {
  for (const char* name : {"cycle.json", "invalid_json.json", "unknown_type.json", "empty.json"}) {
    SCOPED_TRACE(name);
    Result r = fxplorer("compile " + quoted(bad_file(name)) + " -o out.frag");
    EXPECT_EQ(r.code, 2);
    EXPECT_EQ(r.out, "");
    EXPECT_TRUE(r.err.starts_with(bad_file(name) + ":")) << r.err;
    EXPECT_TRUE(files_in_work().empty());
  }
  // An existing output file is left as it was.
  { std::ofstream(dir_ / "work" / "out.frag") << "previous"; }
  Result r = fxplorer("compile " + quoted(bad_file("cycle.json")) + " -o out.frag --target shadertoy");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(fx::test::read_file_bytes(dir_ / "work" / "out.frag"), "previous");
  EXPECT_EQ(files_in_work(), std::vector<std::string>{"out.frag"});
}

// One rule for every command that writes (README "Use"): an output in a missing or read-only
// folder is bad input, exit 2, one line naming the output, and nothing written.
TEST_F(Cli, EveryCommandRefusesAnUnwritableOutputWithCode2) {
  const std::string graph = quoted(std::string(FX_SOURCE_DIR) + "/graphs/examples/mandelbulb.json");
  // A render carrying a graph, for extract (made in a folder of its own so work/ stays empty).
  fs::create_directories(dir_ / "src");
  const std::string image = quoted((dir_ / "src" / "in.png").string());
  ASSERT_EQ(fxplorer("render " + graph + " -o " + image + " --size 8x8 --samples 1 -q").code, 0);
  fs::create_directories(dir_ / "work" / "locked");
  fs::permissions(dir_ / "work" / "locked", fs::perms::owner_read | fs::perms::owner_exec);
  const bool root = ::geteuid() == 0;  // root writes into read-only folders: only the missing folder holds there
  struct Case {
    std::string command, output;
  };
  for (const char* folder : {"no/such/folder", "locked"}) {
    if (root && std::string(folder) == "locked") continue;
    const std::string f = folder;
    for (const Case& c : {Case{"compile " + graph + " -o " + f + "/out.frag", f + "/out.frag"},
                          Case{"compile " + graph + " --target shadertoy -o " + f + "/out.frag", f + "/out.frag"},
                          Case{"extract " + image + " -o " + f + "/g.json", f + "/g.json"},
                          Case{"render " + graph + " -o " + f + "/out.png --size 8x8", f + "/out.png"},
                          Case{"mesh " + graph + " -o " + f + "/out.glb --resolution 16", f + "/out.glb"}}) {
      SCOPED_TRACE(c.command);
      Result r = fxplorer(c.command);
      EXPECT_EQ(r.code, 2) << r.err;
      EXPECT_EQ(r.out, "");
      EXPECT_TRUE(r.err.starts_with(c.output + ": cannot write: folder " + f)) << r.err;
      EXPECT_EQ(lines(r.err).size(), 1u) << r.err;
    }
  }
  // tidy rewrites its inputs in place: a graph in a read-only folder is refused before any is written.
  if (!root) {
    fs::permissions(dir_ / "work" / "locked", fs::perms::owner_all);
    const fs::path untidy = dir_ / "work" / "locked" / "g.json";
    fs::copy_file(std::string(FX_SOURCE_DIR) + "/graphs/examples/mandelbulb.json", untidy);
    // Move one node far away so the file is not tidy.
    fx::Graph g = fx::load_graph_file(untidy, fx::NodeLibrary::builtin());
    g.nodes.front().position = {5000, 5000};
    fx::save_graph_file(g, untidy);
    const std::string before = fx::test::read_file_bytes(untidy);
    fs::permissions(dir_ / "work" / "locked", fs::perms::owner_read | fs::perms::owner_exec);
    Result r = fxplorer("tidy locked/g.json");
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_TRUE(r.err.starts_with("locked/g.json: cannot write: folder locked is not writable")) << r.err;
    EXPECT_EQ(fx::test::read_file_bytes(untidy), before);
  }
  fs::permissions(dir_ / "work" / "locked", fs::perms::owner_all);
  fs::remove_all(dir_ / "work" / "locked");
  EXPECT_TRUE(files_in_work().empty());
}

TEST_F(Cli, NodesJsonListsEveryNode) {
  Result r = fxplorer("nodes --json");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  nlohmann::json all = nlohmann::json::parse(r.out);  // throws (fails the test) when not JSON
  ASSERT_TRUE(all.is_array());
  std::vector<std::string> listed;
  for (const auto& node : all) {
    ASSERT_TRUE(node.is_object());
    for (const char* key : {"name", "category", "output", "doc", "inputs", "params"})
      EXPECT_TRUE(node.contains(key)) << node.value("name", "?") << " lacks " << key;
    for (const auto& p : node["params"])
      for (const char* key : {"name", "type", "default"}) EXPECT_TRUE(p.contains(key)) << node["name"] << " param";
    listed.push_back(node["name"]);
  }
  const fx::NodeLibrary builtin = fx::NodeLibrary::builtin();
  std::vector<std::string> library;
  for (const fx::NodeDef* d : builtin.all()) library.push_back(d->name);
  std::sort(listed.begin(), listed.end());
  std::sort(library.begin(), library.end());
  EXPECT_EQ(listed, library);
  for (const char* name : {"sphere", "translate", "union", "mandelbulb", "render"})
    EXPECT_NE(std::find(listed.begin(), listed.end(), name), listed.end()) << name;
  // Plain text lists the same names.
  Result text = fxplorer("nodes");
  ASSERT_EQ(text.code, 0);
  for (const auto& name : library) EXPECT_NE(text.out.find("  " + name + " -> "), std::string::npos) << name;
}

TEST_F(Cli, HelpAndVersionExit0) {
  Result r = fxplorer("--help");
  EXPECT_EQ(r.code, 0);
  for (const char* cmd : {"check", "compile", "nodes"}) EXPECT_NE(r.out.find(cmd), std::string::npos) << cmd;
  r = fxplorer("--version");
  EXPECT_EQ(r.code, 0);
  EXPECT_TRUE(r.out.starts_with("fxplorer ")) << r.out;
  for (const char* cmd : {"check", "compile", "nodes"}) {
    r = fxplorer(std::string(cmd) + " --help");
    EXPECT_EQ(r.code, 0) << cmd;
    EXPECT_NE(r.out.find("Usage"), std::string::npos) << cmd << ": " << r.out;
  }
}

TEST_F(Cli, UsageErrorsExit2) {
  for (const char* args : {"frobnicate", "", "--frobnicate", "check", "check --frobnicate x.json",
                           "compile --target hlsl x.json", "nodes --json --markdown"}) {
    SCOPED_TRACE(args);
    Result r = fxplorer(args);
    EXPECT_EQ(r.code, 2);
    EXPECT_FALSE(r.err.empty());
  }
  EXPECT_TRUE(files_in_work().empty());
}

}  // namespace

namespace {

// fxplorer tidy: only positions change, in the file's own formatting; --check reports; a bad file
// among several leaves every file untouched.
TEST_F(Cli, TidyMovesOnlyPositions) {
  std::string text = fx::test::read_file_bytes(FX_SOURCE_DIR "/graphs/composed/mandelbox-from-folds.json");
  auto scrambled = nlohmann::json::parse(text);
  for (auto& n : scrambled["nodes"]) n["position"] = {0, 0};
  std::ofstream(dir_ / "work" / "g.json") << scrambled.dump(2);
  Result r = fxplorer("tidy --check g.json");
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_EQ(r.out, "g.json: not tidy\n");
  r = fxplorer("tidy g.json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto lib = fx::NodeLibrary::builtin();
  fx::Graph before = fx::parse_graph(scrambled.dump(), "g.json", lib);
  fx::Graph after = fx::load_graph_file(dir_ / "work" / "g.json", lib);
  ASSERT_EQ(after.nodes.size(), before.nodes.size());
  std::set<std::array<double, 2>> spots;
  for (size_t i = 0; i < after.nodes.size(); ++i) {
    spots.insert(after.nodes[i].position);
    after.nodes[i].position = before.nodes[i].position;
  }
  EXPECT_EQ(spots.size(), after.nodes.size()) << "every node has its own place";
  EXPECT_EQ(fx::serialize_graph(after), fx::serialize_graph(before)) << "nothing but positions changed";
  EXPECT_EQ(fxplorer("tidy --check g.json").code, 0);
  // A bad file: exit 2, the good one beside it is not rewritten.
  std::ofstream(dir_ / "work" / "h.json") << scrambled.dump(2);
  std::ofstream(dir_ / "work" / "bad.json") << "{ not json";
  r = fxplorer("tidy h.json bad.json");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("bad.json"), std::string::npos) << r.err;
  EXPECT_EQ(fx::test::read_file_bytes(dir_ / "work" / "h.json"), scrambled.dump(2));
}

}  // namespace
