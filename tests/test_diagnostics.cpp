// SPDX-License-Identifier: MIT
// Typed diagnostics: every kind of bad input carries its DiagnosticKind (code reacts to the kind,
// never to a message's words); node-file metadata problems name their exact line, column and
// JSON pointer; the generator's schedule relies on validation for cycles; an atomic write that
// fails leaves neither a half-written file nor its temporary.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "fx/atomic_write.h"
#include "fx/codegen.h"
#include "fx/codegen_passes.h"
#include "fx/glsl_validator.h"
#include "fx/graph_io.h"
#include "fx/graph_validation.h"
#include "fx/image_io.h"
#include "fx/json_reader.h"
#include "test_support.h"

namespace {

namespace fs = std::filesystem;
using fx::DiagnosticKind;

const fx::NodeLibrary& library() {
  static const fx::NodeLibrary lib = fx::NodeLibrary::builtin();
  return lib;
}

// The diagnostics of loading and generating a graph text ({} when it is fine).
std::vector<fx::Diagnostic> problems_of(const std::string& text) {
  try {
    fx::Graph g = fx::parse_graph(text, "g.json", library());
    fx::generate_shader(g, library());
  } catch (const fx::InputError& e) {
    return e.diagnostics();
  }
  return {};
}

std::string graph(const std::string& nodes, const std::string& links = "") {
  return R"({"format": "fxplorer-graph", "version": 1, "nodes": [)" + nodes + R"(], "links": [)" + links + "]}";
}

const std::string kRender = R"({"id": "render", "type": "render"})";
const std::string kBall = R"({"id": "ball", "type": "sphere"})";
const std::string kBallLink = R"({"from": "ball.out", "to": "render.scene"})";

struct KindCase {
  const char* what;
  std::string text;
  DiagnosticKind kind;
  std::string pointer;
};

TEST(Diagnostics, EachKindOfBadGraphCarriesItsKind) {
  const std::vector<KindCase> cases = {
      {"not JSON", R"({"format": )", DiagnosticKind::Syntax, ""},
      {"number beyond double",
       graph(R"({"id": "ball", "type": "sphere", "params": {"radius": 1e999}}, )" + kRender, kBallLink),
       DiagnosticKind::Syntax, "/nodes/0/params/radius"},
      {"empty file", "  ", DiagnosticKind::Io, ""},
      {"wrong format", R"({"format": "other", "version": 1, "nodes": []})", DiagnosticKind::Structure, "/format"},
      {"nodes not an array", R"({"format": "fxplorer-graph", "version": 1, "nodes": 3})", DiagnosticKind::Structure,
       "/nodes"},
      {"unknown field", graph(R"({"id": "ball", "type": "sphere", "parms": {}}, )" + kRender, kBallLink),
       DiagnosticKind::Structure, "/nodes/0/parms"},
      {"param of no param's shape",
       graph(R"({"id": "ball", "type": "sphere", "params": {"radius": {}}}, )" + kRender, kBallLink),
       DiagnosticKind::BadValue, "/nodes/0/params/radius"},
      {"unsafe id",
       graph(R"({"id": "9ball", "type": "sphere"}, )" + kRender, R"({"from": "9ball.out", "to": "render.scene"})"),
       DiagnosticKind::BadId, "/nodes/0/id"},
      {"duplicate id", graph(kBall + ", " + kBall + ", " + kRender, kBallLink), DiagnosticKind::BadId, "/nodes/1/id"},
      {"unknown node type", graph(R"({"id": "ball", "type": "spehre"}, )" + kRender, kBallLink),
       DiagnosticKind::UnknownNodeType, "/nodes/0/type"},
      {"unknown param", graph(R"({"id": "ball", "type": "sphere", "params": {"radus": 1}}, )" + kRender, kBallLink),
       DiagnosticKind::UnknownParam, "/nodes/0/params/radus"},
      {"wrong value type",
       graph(R"({"id": "ball", "type": "sphere", "params": {"radius": true}}, )" + kRender, kBallLink),
       DiagnosticKind::BadValue, "/nodes/0/params/radius"},
      {"out of range", graph(R"({"id": "ball", "type": "sphere", "params": {"radius": 500}}, )" + kRender, kBallLink),
       DiagnosticKind::Range, "/nodes/0/params/radius"},
      {"link from a missing node", graph(kBall + ", " + kRender, R"({"from": "bal.out", "to": "render.scene"})"),
       DiagnosticKind::BadLink, "/links/0/from"},
      {"link to a missing port", graph(kBall + ", " + kRender, R"({"from": "ball.out", "to": "render.scen"})"),
       DiagnosticKind::BadLink, "/links/0/to"},
      {"two links into one input",
       graph(kBall + R"(, {"id": "b2", "type": "sphere"}, )" + kRender,
             kBallLink + R"(, {"from": "b2.out", "to": "render.scene"})"),
       DiagnosticKind::BadLink, "/links/1"},
      {"incompatible types",
       graph(
           kBall + R"(, {"id": "move", "type": "translate"}, )" + kRender,
           R"({"from": "move.out", "to": "render.scene"}, {"from": "ball.out", "to": "move.in"}, {"from": "ball.out", "to": "move.offset"})"),
       DiagnosticKind::TypeMismatch, "/links/2"},
      {"cycle",
       graph(
           R"({"id": "a", "type": "translate"}, {"id": "b", "type": "translate"}, )" + kRender,
           R"({"from": "a.out", "to": "render.scene"}, {"from": "b.out", "to": "a.in"}, {"from": "a.out", "to": "b.in"})"),
       DiagnosticKind::Cycle, "/nodes/0"},
      {"required input unconnected",
       graph(R"({"id": "move", "type": "translate"}, )" + kRender, R"({"from": "move.out", "to": "render.scene"})"),
       DiagnosticKind::MissingInput, "/nodes/0"},
      {"no output node", graph(kBall), DiagnosticKind::Output, "/nodes"},
      {"output not an output node",
       R"({"format": "fxplorer-graph", "version": 1, "output": "ball", "nodes": [)" + kBall + ", " + kRender +
           R"(], "links": [)" + kBallLink + "]}",
       DiagnosticKind::Output, "/output"},
  };
  for (const KindCase& c : cases) {
    SCOPED_TRACE(c.what);
    const auto ds = problems_of(c.text);
    ASSERT_EQ(ds.size(), 1u) << (ds.empty() ? "no problem" : ds[0].to_string() + " ... " + ds.back().to_string());
    EXPECT_EQ(ds[0].kind, c.kind) << ds[0].to_string() << " is " << fx::diagnostic_kind_name(ds[0].kind);
    EXPECT_EQ(ds[0].pointer, c.pointer) << ds[0].to_string();
  }
}

TEST(Diagnostics, AMissingFileIsIo) {
  try {
    fx::load_graph_file("no/such/graph.json", library());
    FAIL() << "expected an error";
  } catch (const fx::InputError& e) {
    ASSERT_EQ(e.diagnostics().size(), 1u);
    EXPECT_EQ(e.diagnostics()[0].kind, DiagnosticKind::Io);
  }
}

TEST(Diagnostics, KindNamesAreDistinct) {
  std::set<std::string> names;
  for (int k = 0; k <= static_cast<int>(DiagnosticKind::Option); ++k)
    EXPECT_TRUE(names.insert(std::string(fx::diagnostic_kind_name(static_cast<DiagnosticKind>(k)))).second) << k;
  EXPECT_EQ(fx::diagnostic_kind_name(DiagnosticKind::Cycle), "cycle");
  EXPECT_EQ(fx::diagnostic_kind_name(DiagnosticKind::TypeMismatch), "type_mismatch");
}

TEST(Diagnostics, WithFileNamesOnlyThoseWithoutAFile) {
  std::vector<fx::Diagnostic> ds(2);
  ds[1].file = "other.glsl";
  ds = fx::with_file(std::move(ds), "g.json");
  EXPECT_EQ(ds[0].file, "g.json");
  EXPECT_EQ(ds[1].file, "other.glsl");
}

// A node that compiles to a GLSL type error, to get shader errors.
const char* const kBrokenNode = R"(/* fxnode
{"name": "broken", "category": "test", "output": "sdf", "doc": "Does not compile.", "params": []}
*/
//--- instance
return Sdf(vec2(1.0), vec3(1.0));
)";

TEST(Diagnostics, ShaderErrorsAreOneConversionWithKindShader) {
  fx::NodeLibrary lib = fx::NodeLibrary::builtin();
  lib.add(fx::parse_node_file(kBrokenNode, "test/broken.glsl"));
  fx::Graph g = fx::parse_graph(
      graph(R"({"id": "oops", "type": "broken"}, )" + kRender, R"({"from": "oops.out", "to": "render.scene"})"),
      "g.json", lib);
  auto shader = fx::generate_shader(g, lib);
  auto result = fx::validate_generated(shader, fx::GlslDialect::Desktop450);
  ASSERT_FALSE(result.ok);
  auto ds = fx::shader_error_diagnostics(shader, result, "g.json", "[glsl] ");
  ASSERT_EQ(ds.size(), result.errors.size());
  for (const auto& d : ds) {
    EXPECT_EQ(d.kind, DiagnosticKind::Shader);
    EXPECT_EQ(d.file, "g.json");
    EXPECT_TRUE(d.message.starts_with("[glsl] GLSL error (")) << d.message;
  }
  EXPECT_EQ(ds[0].node_id, "oops");
  EXPECT_NE(ds[0].message.find("test/broken.glsl:5"), std::string::npos) << ds[0].message;
}

// ---- node files

std::vector<std::string> node_file_errors(const std::string& text, std::vector<fx::Diagnostic>* out = nullptr) {
  try {
    fx::parse_node_file(text, "n.glsl");
  } catch (const fx::InputError& e) {
    std::vector<std::string> lines;
    for (const auto& d : e.diagnostics()) {
      // Metadata that is not JSON is a syntax error, as in a graph file; every other problem is the node file's.
      EXPECT_TRUE(d.kind == DiagnosticKind::NodeFile || d.kind == DiagnosticKind::Syntax) << d.to_string();
      lines.push_back(d.to_string());
    }
    if (out) *out = e.diagnostics();
    return lines;
  }
  return {};
}

using Lines = std::vector<std::string>;

TEST(NodeFileDiagnostics, MetadataProblemsNameTheirLineColumnAndPointer) {
  const std::string text =
      "\n"                                                                                             // 1
      "/* fxnode {\"name\": \"blob\", \"category\": \"test\", \"output\": \"sdf\", \"doc\": \"x\",\n"  // 2
      " \"params\": [\n"                                                                               // 3
      "   {\"name\": \"r\", \"type\": \"float\", \"default\": 1.0,\n"                                  // 4
      "    \"min\": \"zero\", \"max\": 2.0}\n"                                                         // 5
      " ]}\n"
      "*/\n"
      "//--- instance\n"
      "return Sdf(length(p) - $r, vec3(1.0));\n";
  std::vector<fx::Diagnostic> ds;
  EXPECT_EQ(node_file_errors(text, &ds),
            Lines{"n.glsl:5:12: at /params/0/min: param 'r' needs both \"min\" and \"max\" as numbers, not a string as "
                  "\"min\""});
  ASSERT_EQ(ds.size(), 1u);
  EXPECT_EQ(ds[0].line, 5);
  EXPECT_EQ(ds[0].column, 12);
  EXPECT_EQ(ds[0].pointer, "/params/0/min");
  EXPECT_EQ(ds[0].kind, DiagnosticKind::NodeFile);
}

TEST(NodeFileDiagnostics, ColumnsOnTheFirstMetadataLineCountFromTheFileLineStart) {
  // The metadata JSON starts after "/* fxnode" on line 1: columns there are the file's columns.
  const std::string text =
      "/* fxnode {\"name\": \"blob\", \"category\": \"test\", \"output\": \"sfd\", \"doc\": \"x\"} */\n"
      "//--- instance\nreturn Sdf(length(p), vec3(1.0));\n";
  const size_t column = text.find("\"sfd\"") + 1;
  EXPECT_EQ(node_file_errors(text),
            Lines{"n.glsl:1:" + std::to_string(column) +
                  ": at /output: unknown output type 'sfd' (did you mean 'sdf'?) (expected sdf, fold, color, light, "
                  "effect, float, vec3 or none)"});
}

TEST(NodeFileDiagnostics, TyposGetDidYouMean) {
  const std::string text =
      "/* fxnode\n"
      "{\"name\": \"blob\", \"category\": \"test\", \"output\": \"sdf\", \"doc\": \"x\",\n"
      " \"inputs\": [{\"name\": \"in\", \"type\": \"sfd\"}],\n"
      " \"params\": [{\"name\": \"r\", \"type\": \"flaot\", \"defualt\": 1.0}]}\n"
      "*/\n"
      "//--- instance\n"
      "return Sdf(length(p) - $rr, vec3(1.0));\n";
  EXPECT_EQ(
      node_file_errors(text),
      (Lines{"n.glsl:3:36: at /inputs/0/type: input 'in' has unknown type 'sfd' (did you mean 'sdf'?)",
             "n.glsl:4:55: at /params/0/defualt: unknown field 'defualt' (did you mean 'default'?); expected name, "
             "type, doc, default, min, max, soft_min, soft_max, scale, options, loop or fast_values",
             "n.glsl:4:35: at /params/0/type: unknown param type 'flaot' (did you mean 'float'?) (expected float, "
             "int, bool, vec2, vec3, vec4, color or enum)",
             "n.glsl:4:13: at /params/0: param 'r' has no \"default\""}));
}

TEST(NodeFileDiagnostics, AMissingMemberPointsAtItsObject) {
  const std::string text =
      "/* fxnode\n"
      "{\"name\": \"blob\", \"output\": \"sdf\", \"doc\": \"x\"}\n"
      "*/\n//--- instance\nreturn Sdf(length(p), vec3(1.0));\n";
  EXPECT_EQ(node_file_errors(text), Lines{"n.glsl:2:1: missing \"category\""});
}

TEST(NodeFileDiagnostics, SyntaxErrorsNameTheFileLineAndColumn) {
  const std::string text =
      "/* fxnode\n"
      "{\"name\": \"blob\",\n"
      " \"category\" \"test\"}\n"
      "*/\n//--- instance\nreturn Sdf(length(p), vec3(1.0));\n";
  std::vector<fx::Diagnostic> ds;
  auto lines = node_file_errors(text, &ds);
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_TRUE(lines[0].starts_with("n.glsl:3:13: invalid metadata JSON")) << lines[0];
  EXPECT_EQ(ds[0].kind, DiagnosticKind::Syntax);
}

TEST(NodeFileDiagnostics, PlaceholderTyposGetDidYouMean) {
  const std::string text =
      "/* fxnode\n"
      "{\"name\": \"blob\", \"category\": \"test\", \"output\": \"sdf\", \"doc\": \"x\",\n"
      " \"params\": [{\"name\": \"radius\", \"type\": \"float\", \"default\": 1.0}]}\n"
      "*/\n//--- instance\nreturn Sdf(length(p) - $raduis, vec3(1.0));\n";
  EXPECT_EQ(node_file_errors(text),
            Lines{"n.glsl:6: '$raduis' is not a param of node type 'blob' (did you mean 'radius'?)"});
}

TEST(JsonPositions, EveryValueHasItsPosition) {
  fx::JsonPositions positions;
  fx::parse_json_bounded("{\"a\": [1, {\"b~/\": null}],\n \"c\\u0041\": \"x,]}\", \"e\": {}, \"f\": []}", "t.json",
                         {"JSON", nullptr, &positions});
  auto at = [&](const std::string& p) {
    auto it = positions.find(p);
    return it == positions.end() ? std::string("none")
                                 : std::to_string(it->second.line) + ":" + std::to_string(it->second.column);
  };
  EXPECT_EQ(at(""), "1:1");
  EXPECT_EQ(at("/a"), "1:7");
  EXPECT_EQ(at("/a/0"), "1:8");
  EXPECT_EQ(at("/a/1"), "1:11");
  EXPECT_EQ(at("/a/1/b~0~1"), "1:19");
  EXPECT_EQ(at("/cA"), "2:13");
  EXPECT_EQ(at("/e"), "2:26");
  EXPECT_EQ(at("/f"), "2:35");
  EXPECT_EQ(positions.size(), 8u);
  // A member that is not there is placed at its nearest ancestor.
  EXPECT_EQ(fx::position_of(positions, "/a/1/missing").column, 11);
  EXPECT_EQ(fx::position_of(positions, "/nothing/here").column, 1);
}

TEST(JsonPositions, AByteOrderMarkCountsAsColumnsLikeSyntaxErrors) {
  fx::JsonPositions positions;
  fx::parse_json_bounded("\xEF\xBB\xBF{\"a\": 1}", "t.json", {"JSON", nullptr, &positions});
  ASSERT_TRUE(positions.count("/a"));
  EXPECT_EQ(positions["/a"].column, 10);
}

// ---- the generator's schedule

TEST(Schedule, ACycleInAHandMadeIndexIsABugNotAnInputError) {
  // generate_shader validates first, so users meet cycles as Cycle diagnostics (above); schedule
  // itself only sees an index that bypassed index_graph.
  fx::Graph g;
  g.output = "render";
  g.nodes = {{"render", "render", {}, {}}, {"t1", "translate", {}, {}}, {"t2", "translate", {}, {}}};
  fx::passes::GraphIndex index;
  index.graph = &g;
  index.defs = {library().find("render"), library().find("translate"), library().find("translate")};
  index.feeds.resize(3);
  index.feeds[0]["scene"] = 1;
  index.feeds[1]["in"] = 2;
  index.feeds[2]["in"] = 1;
  index.output = 0;
  EXPECT_THROW(fx::passes::schedule(index, {true, true, true}), std::logic_error);
}

// ---- atomic writes

class AtomicWrite : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / (std::string("fx_atomic_") + info->name() + "_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::vector<std::string> files() const { return fx::test::file_names_in(dir_); }
  fs::path dir_;
};

TEST_F(AtomicWrite, AWriterThatFailsHalfWayLeavesTheOldFileAndNoTemporary) {
  { std::ofstream(dir_ / "out.txt") << "previous"; }
  EXPECT_THROW(fx::write_atomically(dir_ / "out.txt",
                                    [](const fs::path& tmp) {
                                      std::ofstream(tmp) << "half of it";
                                      throw std::runtime_error("disk full");
                                    }),
               std::runtime_error);
  EXPECT_EQ(files(), std::vector<std::string>{"out.txt"});
  EXPECT_EQ(fx::test::read_file_bytes(dir_ / "out.txt"), "previous");
}

TEST_F(AtomicWrite, AFailedRenameLeavesNoTemporary) {
  // A non-empty folder where the file should go: the rename fails after the bytes are written.
  fs::create_directories(dir_ / "taken" / "inside");
  try {
    fx::write_file_atomically(dir_ / "taken", "bytes");
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_TRUE(std::string(e.what()).starts_with((dir_ / "taken").string() + ": cannot write: ")) << e.what();
  }
  EXPECT_EQ(files(), std::vector<std::string>{"taken"});
}

TEST_F(AtomicWrite, AnImageThatCannotBeWrittenLeavesNoTemporary) {
  fs::create_directories(dir_ / "taken.png" / "inside");
  fx::Image image(4, 4);
  EXPECT_THROW(fx::write_image(image, dir_ / "taken.png", fx::ImageFormat::Png, {}), std::runtime_error);
  EXPECT_EQ(files(), std::vector<std::string>{"taken.png"});
  // And one that succeeds leaves only itself.
  fx::write_image(image, dir_ / "ok.png", fx::ImageFormat::Png, {});
  EXPECT_EQ(files(), (std::vector<std::string>{"ok.png", "taken.png"}));
}

TEST_F(AtomicWrite, ConcurrentWritersUseDistinctTemporaries) {
  // Two writes into one folder at once (the viewer's autosave beside a background render) must
  // not share a temporary: the inner write happens while the outer one's temporary exists.
  fx::write_atomically(dir_ / "a.txt", [&](const fs::path& tmp) {
    std::ofstream(tmp) << "a";
    fx::write_file_atomically(dir_ / "b.txt", "b");
    EXPECT_TRUE(fs::exists(tmp));
  });
  EXPECT_EQ(fx::test::read_file_bytes(dir_ / "a.txt"), "a");
  EXPECT_EQ(fx::test::read_file_bytes(dir_ / "b.txt"), "b");
  EXPECT_EQ(files(), (std::vector<std::string>{"a.txt", "b.txt"}));
}

}  // namespace
