// SPDX-License-Identifier: MIT
// Adaptive sampling (`render --noise T`): in one picture the tiles of flat sky stop at the
// minimum while the tiles of fractal detail go on (their anti-aliasing is noise); --noise 0
// draws every tile's maximum; a render stopped and resumed from its checkpoint with --noise
// ends in the same picture as one run.
#include <gtest/gtest.h>

#include <map>
#include <regex>
#include <string>
#include <utility>

#include "fx/image_io.h"
#include "image_compare.h"
#include "render_cli_test.h"

namespace {

using fx::test::RenderCliTest;

const std::string kBulb = std::string(FX_SOURCE_DIR) + "/graphs/examples/mandelbulb.json";
// Sky on the left half, the bulb on the right: 4x2 tiles of 16 pixels.
const std::string kFrame = " --size 64x32 --tile 16 --camera 0,0,-3,-1.6,0,0 ";

// The "samples per tile" line of --draw-stats: (x, y) of each tile -> its samples.
std::map<std::pair<int, int>, int> tile_samples(const std::string& err) {
  std::map<std::pair<int, int>, int> out;
  const size_t at = err.find("samples per tile");
  if (at == std::string::npos) return out;
  const std::string line = err.substr(at, err.find('\n', at) - at);
  static const std::regex entry(R"((\d+),(\d+) (\d+))");
  for (auto it = std::sregex_iterator(line.begin(), line.end(), entry); it != std::sregex_iterator(); ++it)
    out[{std::stoi((*it)[1]), std::stoi((*it)[2])}] = std::stoi((*it)[3]);
  return out;
}

class RenderAdaptive : public RenderCliTest {};

TEST_F(RenderAdaptive, FlatSkyStopsEarlierThanFractalDetail) {
  const auto run =
      fxplorer("render -q " + kBulb + kFrame + "--samples 24 --noise 0.02 --min-samples 4 --draw-stats -o " +
               path("adaptive.png").string());
  ASSERT_EQ(run.code, 0) << run.err;
  const auto tiles = tile_samples(run.err);
  ASSERT_EQ(tiles.size(), 8u) << run.err;
  // The left column is sky only, the right one the bulb's surface and edges.
  for (int y : {0, 16}) {
    EXPECT_EQ(tiles.at({0, y}), 4) << "sky tile at 0," << y << " stops at the minimum";
    EXPECT_EQ(tiles.at({48, y}), 24) << "detail tile at 48," << y << " takes the maximum";
  }
  // The picture still shows the whole scene (the converged tiles are resolved like the rest).
  const fx::Image image = fx::read_image(path("adaptive.png"));
  EXPECT_GT(image.pixel(2, 2)[2], 0.1f) << "sky";
}

TEST_F(RenderAdaptive, NoiseZeroTakesEveryTilesMaximum) {
  const auto run =
      fxplorer("render -q " + kBulb + kFrame + "--samples 6 --noise 0 --draw-stats -o " + path("fixed.png").string());
  ASSERT_EQ(run.code, 0) << run.err;
  const auto tiles = tile_samples(run.err);
  ASSERT_EQ(tiles.size(), 8u) << run.err;
  for (const auto& [where, samples] : tiles) EXPECT_EQ(samples, 6) << where.first << "," << where.second;
}

TEST_F(RenderAdaptive, CheckpointAndResumeKeepTheAdaptivePicture) {
  const std::string options = kFrame + "--samples 24 --noise 0.02 --min-samples 4 ";
  ASSERT_EQ(fxplorer("render -q " + kBulb + options + "-o " + path("whole.exr").string()).code, 0);
  const std::string checkpoint = path("job.ckpt").string();
  const auto stopped = fxplorer("render -q " + kBulb + options + "--checkpoint " + checkpoint +
                                " --stop-after-tiles 3 -o " + path("resumed.exr").string());
  ASSERT_EQ(stopped.code, 1) << stopped.err;
  const auto resumed = fxplorer("render -q " + kBulb + options + "--resume " + checkpoint + " --draw-stats -o " +
                                path("resumed.exr").string());
  ASSERT_EQ(resumed.code, 0) << resumed.err;
  EXPECT_EQ(tile_samples(resumed.err).size(), 5u) << "only the pending tiles are drawn again";
  EXPECT_TRUE(fx::test::images_similar(fx::read_image(path("resumed.exr")), fx::read_image(path("whole.exr")),
                                       "adaptive_resumed", {1e-6, 0.0, 0.0}));
  // A checkpoint of another threshold is another render.
  ASSERT_EQ(fxplorer("render -q " + kBulb + options + "--checkpoint " + checkpoint + " --stop-after-tiles 3 -o " +
                     path("again.exr").string())
                .code,
            1);
  const auto other = fxplorer("render -q " + kBulb + kFrame + "--samples 24 --noise 0.05 --min-samples 4 --resume " +
                              checkpoint + " -o " + path("again.exr").string());
  EXPECT_EQ(other.code, 2) << other.err;
}

TEST_F(RenderAdaptive, BadNoiseOptionsAreExitTwo) {
  const auto negative = fxplorer("render -q " + kBulb + " --size 8x8 --noise -1 -o " + path("x.png").string());
  EXPECT_EQ(negative.code, 2);
  EXPECT_NE(negative.err.find("--noise"), std::string::npos) << negative.err;
  const auto few =
      fxplorer("render -q " + kBulb + " --size 8x8 --noise 0.1 --min-samples 1 -o " + path("x.png").string());
  EXPECT_EQ(few.code, 2);
  EXPECT_NE(few.err.find("--min-samples 1"), std::string::npos) << few.err;
  EXPECT_FALSE(std::filesystem::exists(path("x.png")));
}

}  // namespace
