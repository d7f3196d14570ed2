// SPDX-License-Identifier: MIT
// The page of `fxplorer export` for real, in Debian's headless Chromium (WebGL2 through ANGLE's
// SwiftShader), driven over the DevTools protocol by tests/web/drive_page.mjs: its picture after
// n samples matches `fxplorer render --samples n` of the same graph, and a slider, a drag and the
// wheel change it; and the page of every example graph draws there without an error. `ctest -L web`
// runs these alone (fx_web_tests).
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "fx/image_io.h"
#include "image_compare.h"

namespace {

namespace fs = std::filesystem;

constexpr int kWidth = 128, kHeight = 96, kSamples = 8;

struct Result {
  int code = -1;
  std::string out;
};

Result shell(const std::string& command) {
  Result r;
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (!pipe) return r;
  char buf[4096];
  for (size_t n; (n = fread(buf, 1, sizeof buf, pipe)) > 0;) r.out.append(buf, n);
  const int status = pclose(pipe);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

using fx::test::psnr;  // image_compare.h: infinity for identical pictures

// One browser run for the whole suite (its start is most of the time): the page exported from
// the example, the native render beside it, and a screenshot after each step, in order.
enum Shot { kStart, kPower3, kPower8Again, kDragged, kZoomed, kEightBit, kHalfFloat, kShots };
constexpr const char* kSteps =
    "set:bulb.power:0:3 set:bulb.power:0:8 drag:40:0 wheel:400 load:format=8bit load:format=half";

class WebPage : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new fs::path(fs::temp_directory_path() / ("fx_web_page_" + std::to_string(::getpid())));
    fs::remove_all(*dir_);
    fs::create_directories(*dir_ / "shots");
    const std::string size = std::to_string(kWidth) + "x" + std::to_string(kHeight);
    const std::string source = FX_SOURCE_DIR "/graphs/examples/mandelbulb.json";
    Result r = shell(std::string(FX_BINARY) + " export " + source + " -o " + page() + " --size " + size);
    setup_log_ = new std::string(r.code == 0 ? "" : "export: " + r.out);
    if (r.code != 0) return;
    r = shell(std::string(FX_BINARY) + " render " + source + " -o " + (*dir_ / "native.png").string() + " --size " +
              size + " --samples " + std::to_string(kSamples) + " -q");
    if (r.code != 0) {
      *setup_log_ = "render: " + r.out;
      return;
    }
    r = shell("node " FX_SOURCE_DIR "/tests/web/drive_page.mjs " + page() + " " + (*dir_ / "shots").string() + " " +
              std::to_string(kSamples) + " " + kSteps);
    if (r.code != 0) *setup_log_ = "drive_page.mjs: " + r.out;
    driver_output_ = new std::string(r.out);
  }
  static void TearDownTestSuite() {
    fs::remove_all(*dir_);
    delete dir_;
    delete setup_log_;
    delete driver_output_;
  }
  void SetUp() override { ASSERT_EQ(*setup_log_, ""); }

  static fx::Image shot(Shot i) { return fx::read_image(*dir_ / "shots" / (std::to_string(i) + ".png")); }
  static fx::Image native() { return fx::read_image(*dir_ / "native.png"); }
  static std::string page() { return (*dir_ / "page.html").string(); }
  static double mean_error(const fx::Image& a, const fx::Image& b) {
    return fx::test::measure_difference(a, b, 0.1).mean_abs_error;
  }

  static inline fs::path* dir_ = nullptr;
  static inline std::string* setup_log_ = nullptr;
  static inline std::string* driver_output_ = nullptr;
};

// Both sides average the same 8 R2-jittered samples per pixel through the same display
// transform, so they differ only by float rounding (SwiftShader's float path and llvmpipe's differ
// in the last bits) and the screenshot's 8-bit quantisation. Measured on this machine: PSNR 80 dB
// with float32 targets, 66 dB with half floats, 45 dB with the 8-bit fallback (tone mapped before
// averaging, each step rounded to 8 bits). Another picture is far below: the same bulb with power
// 3, orbited 40 pixels or zoomed out measures 14-17 dB against the native render. The bounds sit
// well between (45 dB is a mean squared error of 3e-5, about 1.4/255 RMS).
constexpr double kMinPsnr = 45.0, kMinPsnrEightBit = 35.0, kMaxPsnrOtherPicture = 25.0;
constexpr fx::test::ImageTolerance kMatch{0.004, 0.1, 0.005};

TEST_F(WebPage, RendersInChromiumAndMatchesTheNativeRender) {
  EXPECT_NE(driver_output_->find("\"formats\":[\"float32\",\"float32\",\"float32\",\"float32\",\"float32\",\"8-bit\","
                                 "\"half float\"]"),
            std::string::npos)
      << *driver_output_;
  const fx::Image page = shot(kStart), expected = native();
  const double db = psnr(page, expected);
  std::cout << "page (float32) vs native render: PSNR " << db << " dB, mean abs error " << mean_error(page, expected)
            << "\n";
  EXPECT_TRUE(fx::test::images_similar(page, expected, "web_page_vs_native", kMatch));
  EXPECT_GE(db, kMinPsnr);
}

TEST_F(WebPage, ASliderChangesThePictureAndBackRestoresIt) {
  // Power 3 instead of 8 is another shape: far from both pictures of power 8.
  const fx::Image start = shot(kStart), moved = shot(kPower3), back = shot(kPower8Again);
  EXPECT_GT(mean_error(moved, start), 0.03);
  EXPECT_LT(psnr(moved, native()), kMaxPsnrOtherPicture);
  // Back at 8, the accumulation restarted from nothing: the same picture as before.
  EXPECT_GE(psnr(back, start), 60.0);
}

TEST_F(WebPage, DragOrbitsAndTheWheelZooms) {
  const fx::Image start = shot(kPower8Again), orbited = shot(kDragged), zoomed = shot(kZoomed);
  EXPECT_GT(mean_error(orbited, start), 0.02) << "the drag moved the camera";
  EXPECT_LT(psnr(orbited, start), kMaxPsnrOtherPicture);
  EXPECT_GT(mean_error(zoomed, orbited), 0.02) << "the wheel moved it";
  EXPECT_LT(psnr(zoomed, orbited), kMaxPsnrOtherPicture);
}

// Forced through #format=: half floats hold the linear mean to 11 bits, close to float32; the
// 8-bit mean of displayed samples is looser (see kMinPsnr).
TEST_F(WebPage, TheFallbackTargetsStillMatch) {
  const double eight_bit = psnr(shot(kEightBit), native()), half = psnr(shot(kHalfFloat), native());
  std::cout << "fallbacks vs native render: half float " << half << " dB, 8-bit " << eight_bit << " dB\n";
  EXPECT_GE(half, kMinPsnr);
  EXPECT_TRUE(fx::test::images_similar(shot(kHalfFloat), native(), "web_page_half_vs_native", kMatch));
  EXPECT_GE(eight_bit, kMinPsnrEightBit);
  EXPECT_TRUE(fx::test::images_similar(shot(kEightBit), native(), "web_page_8bit_vs_native", {0.02, 0.2, 0.03}));
}

// Every example graph's page in one browser run: exported tiny (16x9, one sample; what is
// tested is that the browser compiles the shader and draws, which the size does not change),
// each page loaded until it has drawn its sample or shown an error. A page ANGLE refuses shows
// only its error (three graphs did: '?:' on the Sdf struct in the combine nodes).
TEST(EveryExampleGraph, ItsPageDrawsInChromium) {
  const fs::path dir = fs::temp_directory_path() / ("fx_web_graphs_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::vector<fs::path> graphs;
  for (const auto& entry : fs::recursive_directory_iterator(FX_SOURCE_DIR "/graphs"))
    if (entry.is_regular_file() && entry.path().extension() == ".json" &&
        !entry.path().filename().string().ends_with(".schema.json"))
      graphs.push_back(entry.path());
  std::sort(graphs.begin(), graphs.end());
  ASSERT_GE(graphs.size(), 45u) << "the example graphs were not found";

  const auto t0 = std::chrono::steady_clock::now();
  std::ofstream list(dir / "pages.txt");
  for (const fs::path& graph : graphs) {
    std::string name = fs::relative(graph, FX_SOURCE_DIR "/graphs").replace_extension(".html").string();
    std::replace(name.begin(), name.end(), '/', '_');
    const fs::path page = dir / name;
    const Result r = shell(std::string(FX_BINARY) + " export " + graph.string() + " -o " + page.string() +
                           " --size 16x9 --samples 1");
    EXPECT_EQ(r.code, 0) << "export " << graph << ": " << r.out;
    if (r.code == 0) list << page.string() << "\n";
  }
  list.close();
  const auto t1 = std::chrono::steady_clock::now();
  const Result r =
      shell("node " FX_SOURCE_DIR "/tests/web/drive_page.mjs --pages " + (dir / "pages.txt").string() + " 1");
  const auto t2 = std::chrono::steady_clock::now();
  // One line per page: {"page":...,"ok":true|false,"error":...}.
  std::istringstream lines(r.out);
  size_t drawn = 0, reported = 0;
  for (std::string line; std::getline(lines, line);) {
    if (!line.starts_with("{\"page\":")) continue;
    ++reported;
    if (line.find("\"ok\":true") != std::string::npos) ++drawn;
    else ADD_FAILURE() << line;
  }
  EXPECT_EQ(reported, graphs.size()) << r.out;
  EXPECT_EQ(drawn, graphs.size());
  EXPECT_EQ(r.code, 0) << r.out;
  using seconds = std::chrono::duration<double>;
  std::cout << graphs.size() << " example graphs: " << drawn << " pages drew in Chromium; export "
            << seconds(t1 - t0).count() << " s, browser " << seconds(t2 - t1).count() << " s\n";
  fs::remove_all(dir);
}

}  // namespace
