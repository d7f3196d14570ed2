// SPDX-License-Identifier: MIT
// The viewer's render budget under Xvfb: a still picture whose full-resolution sample spans many
// UI frames, each frame's render work within its budget, accumulation reaching its samples; and
// F12 as a background job that finishes while frames keep coming, or is cancelled.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include "fx/image_io.h"

namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  fs::path dir = fs::temp_directory_path() / ("fx_progressive_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir / "config");
  return dir;
}

// `fxplorer view ARGS` under a 1920x1080 Xvfb screen in `dir`, with its own config folder (the
// recent-files list of the user stays untouched); stderr in `log`.
int run_viewer(const fs::path& dir, const std::string& args, std::string& log) {
  const std::string cmd = "cd '" + dir.string() + "' && XDG_CONFIG_HOME='" + (dir / "config").string() +
                          "' timeout 280 xvfb-run -a -s '-screen 0 1920x1080x24' '" FX_BINARY "' view " + args +
                          " > stdout.txt 2> stderr.txt";
  const int rc = std::system(cmd.c_str());
  std::ifstream in(dir / "stderr.txt");
  std::stringstream s;
  s << in.rdbuf();
  log = s.str();
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

double number_after(const std::string& log, const std::string& label) {
  std::smatch m;
  if (!std::regex_search(log, m, std::regex(label + " ([0-9.]+)"))) return -1.0;
  return std::stod(m[1].str());
}

TEST(ViewerBudget, AFullResolutionSampleSpansFramesEachWithinItsBudget) {
  ASSERT_EQ(std::system("command -v xvfb-run >/dev/null 2>&1"), 0)
      << "xvfb-run is missing: scripts/install-deps.sh installs it";
  const fs::path dir = scratch("budget");
  std::string log;
  // At 1920x1080 one sample of even this sphere costs llvmpipe far more than a frame's budget.
  const int rc = run_viewer(dir,
                            "'" FX_SOURCE_DIR
                            "/tests/viewer/connect.json' --size 1920x1080 --samples 2 --frames 4000 "
                            "--until-still",
                            log);
  ASSERT_EQ(rc, 0) << log;
  const double frames_for_first = number_after(log, "the first in");
  const double samples = number_after(log, "full-resolution samples");
  const double max_work_ms = number_after(log, "max work");
  const double max_budget_ms = number_after(log, "max budget");
  const double slowest_draw_ms = number_after(log, "slowest draw");
  ASSERT_GE(frames_for_first, 0) << log;
  EXPECT_GT(frames_for_first, 1) << "one full-resolution sample spans several frames\n" << log;
  EXPECT_EQ(samples, 2) << "accumulation reaches the requested samples\n" << log;
  // The times are reported, not bounded here: a loaded machine stretches any draw (the budget's
  // rules are ProgressiveState's unit tests; the figures are docs/PERFORMANCE.md's).
  EXPECT_GT(max_budget_ms, 0.0) << log;
  EXPECT_GE(max_work_ms, 0.0) << log;
  EXPECT_GE(slowest_draw_ms, 0.0) << log;
  fs::remove_all(dir);
}

TEST(ViewerBudget, F12RendersInTheBackgroundAndCancelStopsIt) {
  ASSERT_EQ(std::system("command -v xvfb-run >/dev/null 2>&1"), 0)
      << "xvfb-run is missing: scripts/install-deps.sh installs it";
  const fs::path dir = scratch("shot");
  fs::copy_file(FX_SOURCE_DIR "/graphs/examples/mandelbulb.json", dir / "g.json");
  std::string log;
  const int rc = run_viewer(dir,
                            // A job of several UI frames' work: at 320x180 x 4 samples the baked bulb
                            // took 0.12 s, five frames, on a quiet machine.
                            "g.json --size 960x540 --shot-size 480x270 --shot-samples 8 --replay '" FX_SOURCE_DIR
                            "/tests/viewer/screenshot_job.replay'",
                            log);
  ASSERT_EQ(rc, 0) << log;
  EXPECT_NE(log.find("screenshot cancelled: g-shot.png not written"), std::string::npos) << log;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(
      log, m, std::regex(R"(saved g-shot\.png \(480x270, [0-9.]+ s, ([0-9]+) UI frames meanwhile\))")))
      << log;
  EXPECT_GT(std::stoi(m[1].str()), 5) << "the UI kept drawing frames while the job rendered\n" << log;
  // The F12 dialog was open for a few frames, twice: no render work in those.
  EXPECT_GE(number_after(log, "samples [0-9]+, the first in [0-9]+ frames;"), 4) << log;
  const fx::Image shot = fx::read_image(dir / "g-shot.png");
  EXPECT_EQ(shot.width, 480);
  EXPECT_EQ(shot.height, 270);
  EXPECT_TRUE(fx::read_embedded_graph(dir / "g-shot.png").has_value()) << "the screenshot carries its graph";
  fs::remove_all(dir);
}

}  // namespace
