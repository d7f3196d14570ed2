// SPDX-License-Identifier: MIT
// Generated documentation stays true to the code: docs/nodes.md is what `fxplorer nodes
// --markdown` prints today. Regenerate with:
//   build/release/editor/fxplorer nodes --markdown > docs/nodes.md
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

}  // namespace
