// SPDX-License-Identifier: MIT
// fxplorer extract on files someone sent (editor/cli/cmd_extract.cpp, fx/extracted_graph.h): what a
// PNG or a page carries must read as a graph (the bounded JSON reader, the graph format) or the
// command says so in one line naming the file and exits 2, writing nothing; and what it writes
// never holds a control character a terminal acts on (an escape sequence in a title could set
// the terminal's title or clear it).
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "fx/extracted_graph.h"
#include "fx/graph_io.h"
#include "fx/image_io.h"
#include "render_cli_test.h"
#include "test_support.h"

namespace {

namespace fs = std::filesystem;

const std::string kBulb = std::string(FX_SOURCE_DIR) + "/graphs/examples/mandelbulb.json";

// A byte a terminal acts on: C0 but \n and \t, DEL, or a C1 control in UTF-8 (0xC2 0x80..0x9F).
bool has_terminal_control(const std::string& s) {
  for (size_t i = 0; i < s.size(); ++i) {
    const auto c = static_cast<unsigned char>(s[i]);
    if ((c < 0x20 && c != '\n' && c != '\t') || c == 0x7f) return true;
    if (c == 0xc2 && i + 1 < s.size() && static_cast<unsigned char>(s[i + 1]) >= 0x80 &&
        static_cast<unsigned char>(s[i + 1]) <= 0x9f)
      return true;
  }
  return false;
}

class Extract : public fx::test::FolderCliTest {
 protected:
  // A tiny PNG carrying `graph` as its embedded graph, as a render's would.
  std::string png_carrying(const std::string& graph) {
    fx::Image image(4, 4);
    fx::ImageMetadata metadata;
    metadata.graph_json = graph;
    fx::write_image(image, dir_ / "g.png", fx::ImageFormat::Png, metadata);
    return "g.png";
  }

  // A page of fxplorer export whose graph block holds `graph` instead.
  std::string page_carrying(const std::string& graph) {
    if (!fs::exists(dir_ / "real.html")) {
      const std::string line = "'" FX_BINARY "' export '" + kBulb + "' -o '" + (dir_ / "real.html").string() + "'";
      EXPECT_EQ(std::system(line.c_str()), 0);
    }
    std::string page = fx::test::read_file_bytes(dir_ / "real.html");
    const std::string open = "<script type=\"application/json\" id=\"fxplorer-graph\">\n";
    const size_t begin = page.find(open) + open.size();
    const size_t end = page.find("\n</script>", begin);
    page.replace(begin, end - begin, graph);
    std::ofstream(dir_ / "g.html", std::ios::binary) << page;
    return "g.html";
  }

  // extract refuses the file: exit 2, `lines` lines each naming it (one per problem the graph
  // reader found), nothing on stdout, no -o file.
  void expect_refused(const std::string& file, const std::string& why, long lines = 1) {
    std::string out, err;
    EXPECT_EQ(fxplorer("extract " + file, &out, &err), 2) << why << ": " << err;
    EXPECT_EQ(out, "") << why;
    EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), lines) << why << ": " << err;
    for (size_t at = 0; at < err.size(); at = err.find('\n', at) + 1)
      EXPECT_EQ(err.compare(at, file.size() + 1, file + ":"), 0) << why << ": " << err;
    EXPECT_FALSE(has_terminal_control(err)) << why << ": " << err;
    EXPECT_EQ(fxplorer("extract " + file + " -o back.json", &out, &err), 2) << why;
    EXPECT_FALSE(fs::exists(dir_ / "back.json")) << why;
  }
};

TEST_F(Extract, AnEmbeddedGraphThatIsNotAGraphIsRefusedInOneLine) {
  const std::string deep = std::string(100000, '[') + std::string(100000, ']');
  const std::string raw_escape =  // invalid JSON: a raw ESC in a string
      R"({"format": "fxplorer-graph", "version": 1, "title": ")"
      "\x1b]0;owned\x07\x1b[2J"
      R"(", "nodes": []})";
  for (const auto& [text, why] :
       std::initializer_list<std::pair<std::string, std::string>>{{"garbage \x1b[2J not json {", "garbage"},
                                                                  {"\xc2\x9b"
                                                                   "2J\xc2\x9b"
                                                                   "2J",
                                                                   "C1 controls the JSON reader's message quotes"},
                                                                  {deep, "100000 levels deep"},
                                                                  {raw_escape, "a raw escape sequence"}}) {
    expect_refused(png_carrying(text), "PNG: " + why);
    expect_refused(page_carrying(text), "page: " + why);
  }
  // JSON, but not a graph: the reader's problems, each a line (no "format", no "version").
  expect_refused(png_carrying(R"({"nodes": "not a list"})"), "PNG: JSON but not a graph", 2);
  expect_refused(page_carrying(R"({"nodes": "not a list"})"), "page: JSON but not a graph", 2);
  std::string out, err;
  EXPECT_EQ(fxplorer("extract " + png_carrying(deep), &out, &err), 2);
  EXPECT_NE(err.find("nested more than 100 levels deep"), std::string::npos) << err;
}

TEST_F(Extract, EscapeSequencesInAValidGraphComeOutHarmlessAndTheSameJson) {
  nlohmann::json j = nlohmann::json::parse(fx::test::read_file_bytes(kBulb));
  // ESC and BEL escaped in JSON (harmless text as written) and raw C1 controls (valid JSON:
  // U+009B is CSI, U+009D OSC for terminals that read 8-bit controls) and DEL.
  j["title"] =
      "\x1b]0;owned\x07 \xc2\x9b"
      "2J \xc2\x9d"
      "0;owned\xc2\x9c \x7f";
  const std::string text = j.dump(2, ' ', false, nlohmann::json::error_handler_t::strict);
  ASSERT_TRUE(has_terminal_control(text)) << "the test's input holds raw C1 controls";
  for (const std::string& file : {png_carrying(text), page_carrying(text)}) {
    std::string out, err;
    ASSERT_EQ(fxplorer("extract " + file, &out, &err), 0) << file << ": " << err;
    EXPECT_FALSE(has_terminal_control(out)) << file << ": " << out.substr(0, 400);
    EXPECT_EQ(nlohmann::json::parse(out), j) << file << ": the same JSON";
    EXPECT_NE(out.find(R"(\u009b)"), std::string::npos) << out.substr(0, 400);
  }
}

TEST_F(Extract, AGraphFxplorerWroteComesOutByteForByteEvenWithNodesThisMachineLacks) {
  const std::string canonical = fx::serialize_graph(fx::load_graph_file(kBulb, fx::NodeLibrary::builtin()));
  std::string out, err;
  ASSERT_EQ(fxplorer("extract " + png_carrying(canonical), &out, &err), 0) << err;
  EXPECT_EQ(out, canonical);
  // A node of a saved group type the recipient does not have: still a graph, still extracted
  // (so it can be read and fixed); render and check name the missing type.
  nlohmann::json j = nlohmann::json::parse(canonical);
  j["nodes"][0]["type"] = "my_saved_group";
  const std::string foreign = j.dump(2) + "\n";
  ASSERT_EQ(fxplorer("extract " + png_carrying(foreign), &out, &err), 0) << err;
  EXPECT_EQ(out, foreign);
}

// The minimised inputs kept for the image fuzz harness (tests/fuzz/regressions/image/extract-*),
// through the command: not JSON and too deep are refused, raw C1 controls come out escaped.
TEST_F(Extract, TheRegressionImagesAreRefusedOrComeOutHarmless) {
  const fs::path regressions = fs::path(FX_SOURCE_DIR) / "tests/fuzz/regressions/image";
  for (const char* name : {"extract-graph-not-json.png", "extract-graph-1000-levels-deep.png"}) {
    fs::copy_file(regressions / name, dir_ / name);
    expect_refused(name, name);
  }
  fs::copy_file(regressions / "extract-graph-c1-controls.png", dir_ / "c1.png");
  std::string out, err;
  ASSERT_EQ(fxplorer("extract c1.png", &out, &err), 0) << err;
  EXPECT_FALSE(has_terminal_control(out)) << out;
  EXPECT_NE(out.find(R"(\u009b2J \u009d0;owned\u009c)"), std::string::npos) << out;
}

TEST(ExtractedGraph, WithoutTerminalControlsKeepsTheJsonAndEveryOtherByte) {
  EXPECT_EQ(fx::without_terminal_controls("{\"a\": \"x\xc2\x9by\x7f\"}\r\n"), "{\"a\": \"x\\u009by\\u007f\"}\n");
  // Escapes stay as written, a quote inside a string does not end it, other UTF-8 is kept.
  EXPECT_EQ(fx::without_terminal_controls(R"({"a\"\u001b": "\\", "é": "\u009b"})"),
            R"({"a\"\u001b": "\\", "é": "\u009b"})");
  EXPECT_EQ(fx::without_terminal_controls("[\"\xc2\xa0\"]"), "[\"\xc2\xa0\"]") << "U+00A0 is not a control";
  EXPECT_THROW(fx::checked_extracted_graph("[1, 2", "x.png"), fx::InputError);
}

}  // namespace
