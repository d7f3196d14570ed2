// SPDX-License-Identifier: MIT
// Generated documentation stays true to the code: docs/nodes.md is what `fxplorer nodes
// --markdown` prints today, and docs/generated-example.md's shader is what `fxplorer compile`
// writes for the example graph. Regenerate with:
//   build/release/editor/fxplorer nodes --markdown > docs/nodes.md
//   build/release/editor/fxplorer compile graphs/examples/mandelbulb.json -o mandelbulb.frag  (into the page)
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace {

std::string run(const std::string& command) {
  std::string out;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return out;
  std::array<char, 4096> buffer;
  size_t n;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) out.append(buffer.data(), n);
  pclose(pipe);
  return out;
}

TEST(Docs, NodesMarkdownIsUpToDate) {
  std::ifstream in(FX_SOURCE_DIR "/docs/nodes.md");
  ASSERT_TRUE(in) << "docs/nodes.md is missing";
  std::stringstream committed;
  committed << in.rdbuf();
  std::string generated = run(std::string(FX_BINARY) + " nodes --markdown");
  ASSERT_FALSE(generated.empty());
  EXPECT_TRUE(committed.str() == generated)
      << "docs/nodes.md is stale: run `build/release/editor/fxplorer nodes --markdown > docs/nodes.md`";
}

TEST(Docs, GeneratedExampleIsUpToDate) {
  std::ifstream in(FX_SOURCE_DIR "/docs/generated-example.md");
  ASSERT_TRUE(in) << "docs/generated-example.md is missing";
  std::stringstream page;
  page << in.rdbuf();
  const std::string text = page.str(), open = "```glsl\n";
  const size_t start = text.find(open);
  ASSERT_NE(start, std::string::npos) << "no ```glsl block in docs/generated-example.md";
  const size_t end = text.find("```", start + open.size());
  ASSERT_NE(end, std::string::npos);
  const std::string committed = text.substr(start + open.size(), end - start - open.size());
  const std::string generated =
      run(std::string(FX_BINARY) + " compile " FX_SOURCE_DIR "/graphs/examples/mandelbulb.json");
  ASSERT_FALSE(generated.empty());
  EXPECT_TRUE(committed == generated) << "docs/generated-example.md is stale: put the output of `fxplorer compile "
                                         "graphs/examples/mandelbulb.json` in its glsl block";
}

}  // namespace
