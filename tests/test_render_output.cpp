// SPDX-License-Identifier: MIT
// Image files: every format writes, PNG and EXR carry the graph, writes are atomic, and the
// `render` / `extract` commands turn a render back into its graph.
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "fx/graph_io.h"
#include "fx/image_io.h"
#include "image_compare.h"
#include "render_test_support.h"
#include "test_support.h"

namespace {

namespace fs = std::filesystem;

// A fresh folder per test, removed afterwards.
class TempFolder {
 public:
  TempFolder() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = fs::temp_directory_path() / ("fx-" + std::string(info->name()) + "-" + std::to_string(::getpid()));
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempFolder() {
    std::error_code ignore;
    fs::remove_all(path_, ignore);
  }
  const fs::path& path() const { return path_; }
  size_t entries() const {
    return static_cast<size_t>(std::distance(fs::directory_iterator(path_), fs::directory_iterator()));
  }

 private:
  fs::path path_;
};

fx::Image gradient(int w, int h) {
  fx::Image image(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      float* p = image.pixel(x, y);
      p[0] = float(x) / float(w - 1);
      p[1] = float(y) / float(h - 1);
      p[2] = 0.25f;
      p[3] = 1.0f;
    }
  return image;
}

// Runs fxplorer with `args`; returns its exit code, stderr in `err`.
int run_fxplorer(const std::string& args, std::string* err = nullptr, const std::string& env = "") {
  const fs::path err_file = fs::temp_directory_path() / ("fx-cli-stderr-" + std::to_string(::getpid()));
  const std::string command = env + " \"" FX_BINARY "\" " + args + " > /dev/null 2> \"" + err_file.string() + "\"";
  const int status = std::system(command.c_str());
  if (err != nullptr) *err = fx::test::read_file_bytes(err_file);
  fs::remove(err_file);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

const std::string kExample = std::string(FX_SOURCE_DIR) + "/graphs/examples/mandelbulb.json";

TEST(ImageOutput, EveryFormatWritesAndReadsBack) {
  TempFolder dir;
  const fx::Image image = gradient(40, 20);
  for (const char* name : {"png", "png16", "exr", "tif", "jpg"}) {
    const fx::ImageFormat format = *fx::image_format_from_name(name);
    const fs::path path = dir.path() / (std::string("out.") + name);
    fx::write_image(image, path, format);
    const fx::Image back = fx::read_image(path);
    // JPEG is lossy; the others only quantise.
    const double allowed = format == fx::ImageFormat::Jpeg ? 0.03 : 0.003;
    EXPECT_TRUE(fx::test::images_similar(back, image, std::string("format_") + name, {allowed, 0.1, 0.0})) << name;
  }
  EXPECT_EQ(dir.entries(), 5u) << "no temporary files left";
}

TEST(ImageOutput, PngAndExrCarryTheGraphByteForByte) {
  TempFolder dir;
  const std::string graph =
      "{\n  \"title\": \"Ünïcødé ✓ \\\"quoted\\\"\",\n  \"big\": \"" + std::string(20000, 'x') + "\"\n}\n";
  for (fx::ImageFormat format : {fx::ImageFormat::Png, fx::ImageFormat::Png16, fx::ImageFormat::Exr}) {
    const fs::path path = dir.path() / ("carrier." + std::string(fx::image_format_name(format)));
    fx::write_image(gradient(8, 8), path, format, {graph, "fxplorer test"});
    EXPECT_TRUE(fx::looks_like_image_file(path));
    EXPECT_EQ(fx::read_embedded_graph(path), graph) << fx::image_format_name(format);
  }
  const fs::path jpeg = dir.path() / "plain.jpg";
  fx::write_image(gradient(8, 8), jpeg, fx::ImageFormat::Jpeg, {graph, "fxplorer test"});
  EXPECT_EQ(fx::read_embedded_graph(jpeg), std::nullopt);
}

TEST(ImageOutput, FailedWriteLeavesNothingBehind) {
  TempFolder dir;
  const fs::path folder_in_the_way = dir.path() / "taken.png";
  fs::create_directory(folder_in_the_way);
  EXPECT_THROW(fx::write_image(gradient(8, 8), folder_in_the_way, fx::ImageFormat::Png), std::runtime_error);
  EXPECT_THROW(fx::write_image(gradient(8, 8), dir.path() / "missing" / "x.png", fx::ImageFormat::Png),
               std::runtime_error);
  EXPECT_EQ(dir.entries(), 1u) << "only the folder that was in the way";
}

TEST(ImageOutput, FormatNamesAndExtensions) {
  EXPECT_EQ(fx::image_format_from_name("PNG16"), fx::ImageFormat::Png16);
  EXPECT_EQ(fx::image_format_from_name("tiff"), fx::ImageFormat::Tiff);
  EXPECT_EQ(fx::image_format_from_name("bmp"), std::nullopt);
  EXPECT_EQ(fx::image_format_from_path("a/b.JPEG"), fx::ImageFormat::Jpeg);
  EXPECT_EQ(fx::image_format_from_path("noext"), std::nullopt);
}

TEST(RenderCommand, RenderExtractGivesTheIdenticalGraph) {
  TempFolder dir;
  const fs::path png = dir.path() / "bulb.png", extracted = dir.path() / "bulb.json";
  std::string err;
  ASSERT_EQ(
      run_fxplorer("render \"" + kExample + "\" -o \"" + png.string() + "\" --size 48x27 --samples 1 --quiet", &err), 0)
      << err;
  const fx::Image image = fx::read_image(png);
  EXPECT_EQ(image.width, 48);
  EXPECT_EQ(image.height, 27);
  ASSERT_EQ(run_fxplorer("extract \"" + png.string() + "\" -o \"" + extracted.string() + "\"", &err), 0) << err;
  const fx::Graph original = fx::load_graph_file(kExample, fx::test::builtin_library());
  EXPECT_EQ(fx::test::read_file_bytes(extracted), fx::serialize_graph_compact(original));

  // The render is a shareable graph: rendering the PNG gives the same picture again.
  const fs::path again = dir.path() / "again.png";
  ASSERT_EQ(
      run_fxplorer("render \"" + png.string() + "\" -o \"" + again.string() + "\" --size 48x27 --samples 1 -q", &err),
      0)
      << err;
  EXPECT_TRUE(fx::test::images_similar(fx::read_image(again), image, "render_from_png", {0.0, 0.0, 0.0}));
}

TEST(RenderCommand, CameraOverrideTravelsWithTheGraph) {
  TempFolder dir;
  const fs::path png = dir.path() / "moved.exr";
  std::string err;
  ASSERT_EQ(run_fxplorer("render \"" + kExample + "\" -o \"" + png.string() +
                             "\" --size 16x9 --samples 1 -q --camera 0,0,-3,0,0,0,45",
                         &err),
            0)
      << err;
  const fx::Graph carried = fx::parse_graph(*fx::read_embedded_graph(png), "carried.json", fx::test::builtin_library());
  const fx::Node* render = carried.find(carried.output);
  ASSERT_NE(render, nullptr);
  EXPECT_EQ(std::get<std::vector<double>>(render->params.at("camera_position")), (std::vector<double>{0, 0, -3}));
  EXPECT_EQ(std::get<double>(render->params.at("fov")), 45.0);
}

TEST(RenderCommand, BadInputExitsTwoAndLeavesNoFile) {
  TempFolder dir;
  const std::string out = (dir.path() / "out.png").string();
  const fs::path broken = dir.path() / "broken.json";
  std::ofstream(broken)
      << R"({"format": "fxplorer-graph", "version": 1, "nodes": [{"id": "a", "type": "no_such_node"}]})";
  const fs::path not_json = dir.path() / "garbage.json";
  std::ofstream(not_json) << "{ this is not json";
  const std::string example = "\"" + kExample + "\" ";
  const struct {
    std::string args, expect_in_message;
    bool one_line = true;  // graph problems may be several, one line each
  } cases[] = {
      {"render " + example + "-o " + out + " --size 0x0", "at least 1"},
      {"render " + example + "-o " + out + " --size 100000x100000", "pixels"},
      {"render " + example + "-o " + out + " --size huge", "WIDTHxHEIGHT"},
      {"render " + example + "-o " + out + " --format bmp", "unknown format"},
      {"render " + example + "-o " + (dir.path() / "out.xyz").string(), "format"},
      {"render " + example + "-o /nonexistent-folder/out.png", "does not exist"},
      {"render " + example + "-o " + out + " --samples 0", "--samples"},
      {"render " + example + "-o " + out + " --camera 1,2", "--camera"},
      {"render " + broken.string() + " -o " + out, "no_such_node", false},
      {"render " + not_json.string() + " -o " + out, "garbage.json"},
      {"render " + (dir.path() / "missing.json").string() + " -o " + out, "no such file"},
      {"extract " + broken.string() + " -o " + out, "not a PNG"},
  };
  for (const auto& c : cases) {
    std::string err;
    const std::string quiet = c.args.starts_with("render") ? " -q" : "";
    EXPECT_EQ(run_fxplorer(c.args + quiet, &err), 2) << c.args << "\n" << err;
    EXPECT_NE(err.find(c.expect_in_message), std::string::npos) << c.args << "\n" << err;
    if (c.one_line) {
      EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << "one line: " << err;
    }
  }
  EXPECT_FALSE(fs::exists(out));
  EXPECT_EQ(dir.entries(), 2u) << "only the two input files";
}

// A damaged image (a PNG signature and nothing after it): exit 2, the path said once
// (the image reader's own message starts with it, and extract used to add it again).
TEST(RenderCommand, ExtractFromADamagedImageNamesItOnce) {
  TempFolder dir;
  const fs::path png = dir.path() / "damaged.png";
  std::ofstream(png, std::ios::binary) << std::string("\x89PNG\r\n\x1a\n", 8) << "not really";
  std::string err;
  EXPECT_EQ(run_fxplorer("extract \"" + png.string() + "\" -o \"" + (dir.path() / "g.json").string() + "\"", &err), 2)
      << err;
  // libpng itself may print a "libpng error: ..." line of its own first; fxplorer's is one line.
  const auto first = err.find(png.string());
  ASSERT_NE(first, std::string::npos) << err;
  EXPECT_EQ(err.find(png.string(), first + 1), std::string::npos) << "the path once: " << err;
  EXPECT_EQ(err.find('\n', first), err.size() - 1) << "fxplorer's message is the last line, and one line: " << err;
  EXPECT_FALSE(fs::exists(dir.path() / "g.json"));
}

TEST(RenderCommand, NoGlContextExitsOneWithOneLine) {
  TempFolder dir;
  const std::string out = (dir.path() / "out.png").string();
  std::string err;
  // glvnd finds no EGL vendor: what a machine without any GL driver looks like.
  EXPECT_EQ(run_fxplorer("render \"" + kExample + "\" -o " + out + " --size 8x8 -q", &err,
                         "__EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent.json"),
            1)
      << err;
  EXPECT_NE(err.find("OpenGL 4.5"), std::string::npos) << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  EXPECT_FALSE(fs::exists(out));
}

TEST(RenderCommand, BenchPrintsFrameTimesAndRenderer) {
  const fs::path log = fs::temp_directory_path() / ("fx-bench-" + std::to_string(::getpid()));
  const std::string command = "\"" FX_BINARY "\" render \"" + kExample + "\" --size 32x18 --samples 1 --bench 2 > \"" +
                              log.string() + "\" 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0) << fx::test::read_file_bytes(log);
  const std::string text = fx::test::read_file_bytes(log);
  fs::remove(log);
  EXPECT_NE(text.find("median"), std::string::npos) << text;
  EXPECT_NE(text.find("GL_RENDERER: "), std::string::npos) << text;
}

TEST(RenderCommand, BenchPrintsTheDrawStats) {
  const fs::path log = fs::temp_directory_path() / ("fx-bench-stats-" + std::to_string(::getpid()));
  const std::string command = "\"" FX_BINARY "\" render \"" + kExample + "\" --size 32x18 --samples 2 --bench 1 > \"" +
                              log.string() + "\" 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0) << fx::test::read_file_bytes(log);
  const std::string text = fx::test::read_file_bytes(log);
  fs::remove(log);
  EXPECT_NE(text.find("draws: 2, slowest"), std::string::npos) << text;
  EXPECT_NE(text.find("piece sides used: "), std::string::npos) << text;
}

// The part of a --draw-stats line after `label`, up to the next ';'.
std::string stats_field(const std::string& text, const std::string& label) {
  const size_t at = text.find(label);
  if (at == std::string::npos) return "";
  const size_t from = at + label.size();
  return text.substr(from, text.find(';', from) - from);
}

TEST(RenderCommand, CostlySceneCutsItsDrawsToTheBudget) {
  // The bench Mandelbox with march limits raised far past the defaults: each ray is costly.
  TempFolder dir;
  fx::Graph graph =
      fx::load_graph_file(std::string(FX_SOURCE_DIR) + "/graphs/bench/mandelbox.json", fx::test::builtin_library());
  fx::Node* render = graph.find(graph.output);
  ASSERT_NE(render, nullptr);
  render->params["max_steps"] = 4096.0;
  render->params["threshold"] = std::string("absolute");
  render->params["epsilon"] = 0.000001;
  const fs::path costly = dir.path() / "costly.json";
  std::ofstream(costly) << fx::serialize_graph(graph);
  std::string err;
  ASSERT_EQ(run_fxplorer("render \"" + costly.string() + "\" -o \"" + (dir.path() / "out.png").string() +
                             "\" --size 64x48 --samples 3 --draw-budget 0.002 --draw-stats -q",
                         &err),
            0)
      << err;
  const std::string sides = stats_field(err, "piece sides used: ");
  EXPECT_NE(sides.find(','), std::string::npos) << "the pieces shrank: " << err;
  // The renderer keeps cutting until a draw fits; it reports the slowest at the side it settled on
  // (how long that took is the machine's, not bounded here: DrawSizer's unit tests hold the rule).
  const int final_side = std::stoi(sides.substr(sides.rfind(',') + 1));
  EXPECT_GE(final_side, fx::kMinDrawSide) << err;
  EXPECT_GE(std::stod(stats_field(err, "slowest at the final side ")), 0.0) << err;
}

TEST(RenderCommand, InjectedDrawFailureGivesTheCleanPicture) {
  TempFolder dir;
  const fs::path clean = dir.path() / "clean.png", failed = dir.path() / "failed.png";
  const std::string args = " --size 48x27 --samples 2 --tile 16 -q --draw-stats";
  std::string err;
  ASSERT_EQ(run_fxplorer("render \"" + kExample + "\" -o \"" + clean.string() + "\"" + args, &err), 0) << err;
  EXPECT_NE(err.find("recoveries: 0"), std::string::npos) << err;
  ASSERT_EQ(run_fxplorer("render \"" + kExample + "\" -o \"" + failed.string() + "\"" + args, &err,
                         "FX_INJECT_DRAW_FAILURE=7"),
            0)
      << err;
  EXPECT_NE(err.find("recoveries: 1"), std::string::npos) << err;
  EXPECT_EQ(fx::read_image(failed).rgba, fx::read_image(clean).rgba);
  EXPECT_EQ(run_fxplorer("render \"" + kExample + "\" -o \"" + failed.string() + "\"" + args, &err,
                         "FX_INJECT_DRAW_FAILURE=x"),
            2);
  EXPECT_NE(err.find("FX_INJECT_DRAW_FAILURE"), std::string::npos) << err;
}

TEST(RenderCommand, StoppedRenderResumesFromItsCheckpoint) {
  TempFolder dir;
  const fs::path whole = dir.path() / "whole.png", resumed = dir.path() / "resumed.png",
                 checkpoint = dir.path() / "render.ckpt";
  const std::string args = " --size 48x27 --samples 2 --tile 16 -q";
  const std::string source = "render \"" + kExample + "\" -o \"";
  std::string err;
  ASSERT_EQ(run_fxplorer(source + whole.string() + "\"" + args, &err), 0) << err;
  // 3 x 2 tiles; stopped after 2, as a crash would.
  EXPECT_EQ(run_fxplorer(source + resumed.string() + "\"" + args + " --checkpoint \"" + checkpoint.string() +
                             "\" --stop-after-tiles 2",
                         &err),
            1);
  EXPECT_NE(err.find("stopped after 2 tile(s)"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(resumed));
  ASSERT_TRUE(fs::exists(checkpoint));

  // A checkpoint of another render is refused, naming it.
  EXPECT_EQ(run_fxplorer(source + resumed.string() + "\" --size 48x27 --samples 3 --tile 16 -q --resume \"" +
                             checkpoint.string() + "\"",
                         &err),
            2);
  EXPECT_NE(err.find(checkpoint.string() + ": the checkpoint belongs to another graph"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(resumed));

  ASSERT_EQ(run_fxplorer(source + resumed.string() + "\"" + args + " --resume \"" + checkpoint.string() +
                             "\" --checkpoint \"" + checkpoint.string() + "\"",
                         &err),
            0)
      << err;
  EXPECT_EQ(fx::read_image(resumed).rgba, fx::read_image(whole).rgba);
  EXPECT_FALSE(fs::exists(checkpoint)) << "a finished render leaves no checkpoint";

  const fs::path garbage = dir.path() / "garbage.ckpt";
  std::ofstream(garbage) << "not a checkpoint";
  EXPECT_EQ(run_fxplorer(source + resumed.string() + "\"" + args + " --resume \"" + garbage.string() + "\"", &err), 2);
  EXPECT_NE(err.find(garbage.string() + ": not an fxplorer render checkpoint"), std::string::npos) << err;
}

}  // namespace
