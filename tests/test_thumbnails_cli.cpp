// SPDX-License-Identifier: MIT
// `fxplorer thumbnails DIR` through the light executable (forwarded to fxplorer-gl): one PNG per
// good graph at the asked size, named by content hash; a second run finds them cached and renders
// nothing; a corrupt cached file is rendered again; a bad graph is named and the exit code is 2.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

#include "fx/image_io.h"
#include "test_support.h"

namespace {

namespace fs = std::filesystem;

struct CommandRun {
  int code = -1;
  std::string out, err;
};

// `fxplorer ARGS` in `dir` with its XDG cache there too.
CommandRun thumbnails(const fs::path& dir, const std::string& args) {
  const std::string line = "cd '" + dir.string() + "' && XDG_CACHE_HOME='" + (dir / "cache").string() + "' '" +
                           FX_BINARY + "' thumbnails " + args + " > out.txt 2> err.txt";
  const int status = std::system(line.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, fx::test::read_file_bytes(dir / "out.txt"),
          fx::test::read_file_bytes(dir / "err.txt")};
}

int count(const std::string& text, const std::string& word) {
  int n = 0;
  for (size_t at = text.find(word); at != std::string::npos; at = text.find(word, at + 1)) ++n;
  return n;
}

std::string sphere_graph(double radius, const char* color_node) {
  std::string nodes = R"({"id": "ball", "type": "sphere", "params": {"radius": )" + std::to_string(radius) +
                      R"(}}, {"id": "render", "type": "render", "params": {"camera_position": [0, 0.6, -3]}})";
  std::string links = R"({"from": "ball.out", "to": "render.scene"})";
  if (color_node) {
    nodes += std::string(R"(, {"id": "paint", "type": ")") + color_node + R"("})";
    links += R"(, {"from": "paint.out", "to": "render.color"})";
  }
  return R"({"format": "fxplorer-graph", "version": 1, "output": "render", "nodes": [)" + nodes + R"(], "links": [)" +
         links + "]}";
}

double luminance_stddev(const fx::Image& img) {
  double sum = 0, sum2 = 0;
  const int n = img.width * img.height;
  for (int i = 0; i < n; ++i) {
    const float* p = &img.rgba[static_cast<size_t>(i) * 4];
    const double l = 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2];
    sum += l;
    sum2 += l * l;
  }
  return std::sqrt(std::max(0.0, sum2 / n - (sum / n) * (sum / n)));
}

std::vector<fs::path> pngs_in(const fs::path& dir) {
  std::vector<fs::path> out;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.path().extension() == ".png") out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

TEST(ThumbnailsCli, RendersEachGoodGraphOnceNamesTheBadOneAndExits2) {
  const fs::path dir = fs::temp_directory_path() / ("fx_thumbnails_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir / "graphs" / "sub");
  std::ofstream(dir / "graphs" / "ball.json") << sphere_graph(1.0, nullptr);
  std::ofstream(dir / "graphs" / "sub" / "red.json") << sphere_graph(0.8, "rainbow");
  std::ofstream(dir / "graphs" / "bad.json") << R"({"format": "fxplorer-graph", "version": 1, "output": "render",
    "nodes": [{"id": "ball", "type": "spher"}, {"id": "render", "type": "render"}], "links": []})";

  CommandRun first = thumbnails(dir, "graphs --size 48x32 --samples 2 -o out");
  EXPECT_EQ(first.code, 2) << first.out << first.err;
  EXPECT_NE(first.err.find("bad.json"), std::string::npos) << first.err;
  EXPECT_NE(first.err.find("spher"), std::string::npos) << first.err;
  EXPECT_EQ(count(first.out, ": rendered "), 2) << first.out;
  const std::vector<fs::path> written = pngs_in(dir / "out");
  ASSERT_EQ(written.size(), 2u) << first.out;
  for (const fs::path& png : written) {
    SCOPED_TRACE(png.string());
    EXPECT_TRUE(std::regex_match(png.filename().string(), std::regex("[0-9a-f]{32}\\.png")));
    const fx::Image img = fx::read_image(png);
    EXPECT_EQ(img.width, 48);
    EXPECT_EQ(img.height, 32);
    EXPECT_GT(luminance_stddev(img), 0.03) << "a blank thumbnail";
    EXPECT_TRUE(fx::read_embedded_graph(png).has_value()) << "the thumbnail carries its graph";
  }
  EXPECT_NE(fx::test::read_file_bytes(written[0]), fx::test::read_file_bytes(written[1]));

  CommandRun second = thumbnails(dir, "graphs --size 48x32 --samples 2 -o out");
  EXPECT_EQ(second.code, 2) << second.err;
  EXPECT_EQ(count(second.out, ": cached "), 2) << second.out;
  EXPECT_EQ(count(second.out, ": rendered "), 0) << second.out;
  EXPECT_NE(second.err.find("bad.json"), std::string::npos) << second.err;

  // A damaged cache file is not shown: it is rendered again, the other stays cached.
  std::ofstream(written[0], std::ios::binary | std::ios::trunc) << "\x89PNG\r\n\x1a\ngarbage";
  CommandRun third = thumbnails(dir, "graphs --size 48x32 --samples 2 -o out");
  EXPECT_EQ(count(third.out, ": rendered "), 1) << third.out;
  EXPECT_EQ(count(third.out, ": cached "), 1) << third.out;
  EXPECT_EQ(fx::read_image(written[0]).width, 48);

  // Without -o the thumbnails go to the Library panel's cache; another size is another thumbnail.
  fs::remove(dir / "graphs" / "bad.json");
  CommandRun cache = thumbnails(dir, "graphs/sub --size 40x30 --samples 1");
  EXPECT_EQ(cache.code, 0) << cache.err;
  EXPECT_EQ(pngs_in(dir / "cache" / "fxplorer" / "thumbnails").size(), 1u) << cache.out;

  CommandRun help = thumbnails(dir, "--help");
  EXPECT_EQ(help.code, 0);
  EXPECT_NE(help.out.find("exit"), std::string::npos) << help.out;
  CommandRun missing = thumbnails(dir, "nowhere");
  EXPECT_EQ(missing.code, 2);
  EXPECT_NE(missing.err.find("nowhere"), std::string::npos) << missing.err;
  fs::remove_all(dir);
}

}  // namespace
