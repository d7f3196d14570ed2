// The page of `fxplorer export` for real, in Debian's headless Chromium (WebGL2 through ANGLE's
// SwiftShader), driven over the DevTools protocol by tests/web/drive_page.mjs: its picture after
// n samples matches `fxplorer render --samples n` of the same graph, and a slider, a drag and the
// wheel change it. `ctest -L web` runs these alone (fx_web_tests).
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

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

double psnr(const fx::Image& a, const fx::Image& b) {
  double sum = 0.0;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x)
      for (int c = 0; c < 3; ++c) {
        const double e = static_cast<double>(a.pixel(x, y)[c]) - static_cast<double>(b.pixel(x, y)[c]);
        sum += e * e;
      }
  const double mse = sum / (3.0 * a.width * a.height);
  return mse > 0.0 ? 10.0 * std::log10(1.0 / mse) : 99.0;
}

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

}  // namespace
