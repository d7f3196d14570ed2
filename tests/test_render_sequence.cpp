// SPDX-License-Identifier: MIT
// render --frames: shards that cover a range exactly once with the same bytes as one render,
// --resume after a kill finishing with every frame whole, frames carrying their graph and
// number, the option errors (exit 2), and the video encoder (ffprobe counts frames and fps).
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <thread>

#include "test_support.h"

namespace {

namespace fs = std::filesystem;

const std::string kMorph = std::string(FX_SOURCE_DIR) + "/graphs/animations/mandelbulb-power-morph.json";

struct Outcome {
  int code = -1;
  std::string err;
};

class RenderSequence : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("fx_seq_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "_" +
            std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // `args` go to the shell as they are (the paths here have no spaces or quotes).
  Outcome sh(const std::string& command) {
    const fs::path err = dir_ / "stderr";
    const int status =
        std::system(("cd " + dir_.string() + " && " + command + " 2>" + err.string() + " </dev/null").c_str());
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, fx::test::read_file_bytes(err)};
  }
  Outcome fxplorer(const std::string& args) { return sh(std::string(FX_BINARY) + " " + args); }

  std::map<std::string, std::string> frames_in(const std::string& sub) const {
    std::map<std::string, std::string> out;
    for (const auto& e : fs::directory_iterator(dir_ / sub))
      out[e.path().filename().string()] = fx::test::read_file_bytes(e.path());
    return out;
  }

  fs::path dir_;
};

TEST_F(RenderSequence, ShardsRenderEachFrameOnceWithTheBytesOfOneRender) {
  Outcome r = fxplorer("render " + kMorph + " -o all/f_%04d.png --frames 10-20:2 --size 32x18 --samples 1 -q");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto all = frames_in("all");
  ASSERT_EQ(all.size(), 6u);
  for (int f = 10; f <= 20; f += 2) {
    char name[32];
    std::snprintf(name, sizeof name, "f_%04d.png", f);
    EXPECT_TRUE(all.count(name)) << name;
  }
  EXPECT_NE(all.at("f_0010.png"), all.at("f_0020.png")) << "the power moves between frames";
  for (int i = 0; i < 4; ++i) {
    r = fxplorer("render " + kMorph + " -o shards/f_%04d.png --frames 10-20:2 --shard " + std::to_string(i) +
                 "/4 --size 32x18 --samples 1 -q");
    ASSERT_EQ(r.code, 0) << r.err;
  }
  EXPECT_EQ(frames_in("shards"), all) << "every frame exactly once, byte-identical on any shard";
}

TEST_F(RenderSequence, ResumeAfterAKillFinishesWithEveryFrameWhole) {
  const std::string args = "render " + kMorph + " -o frames/f_%03d.png --frames 0-11 --size 96x54 --samples 6 -q";
  ASSERT_EQ(
      fxplorer(args.substr(0, args.find("frames/")) + "ref/f_%03d.png --frames 0-11 --size 96x54 --samples 6 -q").code,
      0);
  const auto reference = frames_in("ref");
  ASSERT_EQ(reference.size(), 12u);

  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    ::execl("/bin/sh", "sh", "-c",
            ("cd " + dir_.string() + " && exec " + FX_BINARY + " " + args + " 2>/dev/null").c_str(),
            static_cast<char*>(nullptr));
    ::_exit(127);
  }
  // Kill it mid-sequence, with some frames written and others not.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (std::chrono::steady_clock::now() < deadline) {
    std::error_code ec;
    if (fs::exists(dir_ / "frames" / "f_003.png", ec)) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  const auto partial = frames_in("frames");
  size_t whole = 0;
  for (const auto& [name, bytes] : partial) {
    if (name.starts_with(".")) continue;  // the temporary file of the frame being written
    EXPECT_EQ(bytes, reference.at(name)) << name << " is whole";
    ++whole;
  }
  ASSERT_GE(whole, 4u);
  ASSERT_LT(whole, 12u) << "killed before the end (make the frames slower if this machine is fast)";

  Outcome r = fxplorer(args.substr(0, args.size() - 3) + " --resume");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(
      r.err.find(std::to_string(12 - whole) + " frame(s) rendered, " + std::to_string(whole) + " already complete"),
      std::string::npos)
      << r.err;
  auto done = frames_in("frames");
  std::erase_if(done, [](const auto& entry) { return entry.first.starts_with("."); });
  EXPECT_EQ(done, reference);
}

TEST_F(RenderSequence, AFrameCarriesItsGraphAndNumber) {
  ASSERT_EQ(fxplorer("render " + kMorph + " -o one.png --frames 7 --size 16x9 --samples 1 -q").code, 0);
  const std::string png = fx::test::read_file_bytes(dir_ / "one.png");
  EXPECT_NE(png.find(std::string("fxplorer:frame\0007", 16)), std::string::npos);
  ASSERT_EQ(sh(std::string(FX_BINARY) + " extract one.png -o carried.json").code, 0);
  const std::string graph = fx::test::read_file_bytes(dir_ / "carried.json");
  EXPECT_NE(graph.find("\"param\":\"bulb.power\""), std::string::npos) << graph;
  EXPECT_EQ(std::count(graph.begin(), graph.end(), '\n'), 1) << "embedded compactly, on one line";
  // The same frame rendered from the graph the image carries gives the same bytes.
  ASSERT_EQ(fxplorer("render one.png -o again.png --frames 7 --size 16x9 --samples 1 -q").code, 0);
  EXPECT_EQ(fx::test::read_file_bytes(dir_ / "again.png"), png);
}

// A frame on disk is complete only if it is this render's: tests/data/writes/truncated-frame.png
// is frame 1 of this sequence cut in half (as a full disk or a killed copy leaves it), and a frame
// of another size, one of another number and bytes that only start like a PNG are redrawn too.
TEST_F(RenderSequence, ResumeRedrawsEveryFrameThatIsNotWhole) {
  const std::string args = " --frames 0-4 --size 32x18 --samples 1 -q";
  ASSERT_EQ(fxplorer("render " + kMorph + " -o ref/f_%04d.png" + args).code, 0);
  const auto reference = frames_in("ref");
  ASSERT_EQ(reference.size(), 5u);
  fs::create_directories(dir_ / "frames");
  fs::copy_file(dir_ / "ref" / "f_0000.png", dir_ / "frames" / "f_0000.png");
  fs::copy_file(fs::path(FX_TEST_DATA_DIR) / "writes" / "truncated-frame.png", dir_ / "frames" / "f_0001.png");
  ASSERT_EQ(fxplorer("render " + kMorph + " -o frames/f_0002.png --frames 2 --size 16x9 --samples 1 -q").code, 0);
  std::ofstream(dir_ / "frames" / "f_0003.png", std::ios::binary) << "\x89PNG\r\n\x1a\nnot a picture";
  fs::copy_file(dir_ / "ref" / "f_0000.png", dir_ / "frames" / "f_0004.png");  // frame 0's file

  Outcome r = fxplorer("render " + kMorph + " -o frames/f_%04d.png --resume" + args.substr(0, args.size() - 3));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("4 frame(s) rendered (4 over bad files), 1 already complete"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("frames/f_0001.png: note: drawing the frame again: it is truncated or corrupt"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("frames/f_0002.png: note: drawing the frame again: it is 16x9, not 32x18"), std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("frames/f_0003.png: note: drawing the frame again: it does not open as png"), std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("frames/f_0004.png: note: drawing the frame again: it is frame 0, not 4"), std::string::npos)
      << r.err;
  EXPECT_EQ(frames_in("frames"), reference);
  // And now everything is complete.
  r = fxplorer("render " + kMorph + " -o frames/f_%04d.png --resume" + args.substr(0, args.size() - 3));
  EXPECT_NE(r.err.find("0 frame(s) rendered, 5 already complete"), std::string::npos) << r.err;
}

TEST_F(RenderSequence, VideoRefusesABadFrameWithOneLine) {
  ASSERT_EQ(fxplorer("render " + kMorph + " -o frames/f_%04d.png --frames 0-3 --size 32x18 --samples 1 -q").code, 0);
  fs::copy_file(fs::path(FX_TEST_DATA_DIR) / "writes" / "truncated-frame.png", dir_ / "frames" / "f_0001.png",
                fs::copy_options::overwrite_existing);
  Outcome r = fxplorer("video frames -o v.mp4");
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find("frames/f_0001.png: a bad frame: it is truncated or corrupt"), std::string::npos) << r.err;
  EXPECT_EQ(fx::test::file_names_in(dir_), (std::vector<std::string>{"frames", "stderr"})) << "no video, no temporary";
}

// ffmpeg -loglevel error exits 0 after frames it could not decode: `video` reads what it says and
// counts what it encoded. A stand-in ffmpeg on PATH says each of those things.
TEST_F(RenderSequence, VideoFailsWhenFfmpegReportsAnErrorOrEncodesFewerFrames) {
  ASSERT_EQ(fxplorer("render " + kMorph + " -o frames/f_%04d.png --frames 0-3 --size 32x18 --samples 1 -q").code, 0);
  fs::create_directories(dir_ / "bin");
  auto fake_ffmpeg = [&](const std::string& body) {
    std::ofstream(dir_ / "bin" / "ffmpeg") << "#!/bin/sh\nfor a; do last=$a; done\necho fake > \"$last\"\n"
                                           << body << "\nexit 0\n";
    fs::permissions(dir_ / "bin" / "ffmpeg", fs::perms::owner_all);
  };
  const std::string path = "PATH=" + (dir_ / "bin").string() + ":$PATH ";
  fake_ffmpeg(
      "echo '[png @ 0x55d0c0] inflate returned error -5' >&2\n"
      "echo 'Error while decoding stream #0:0: Invalid data found when processing input' >&2\n"
      "echo frame=4 >&3");
  Outcome r = sh(path + FX_BINARY + " video frames -o v.mp4");
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find("v.mp4: cannot encode frames/f_%04d.png: ffmpeg: inflate returned error -5"), std::string::npos)
      << r.err;
  fake_ffmpeg("echo frame=2 >&3\necho frame=3 >&3\necho progress=end >&3");
  r = sh(path + FX_BINARY + " video frames -o v.mp4");
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("ffmpeg encoded 3 of the 4 frames"), std::string::npos) << r.err;
  fake_ffmpeg("echo frame=4 >&3\necho progress=end >&3");
  r = sh(path + FX_BINARY + " video frames -o v.mp4 -q");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(fx::test::file_names_in(dir_), (std::vector<std::string>{"bin", "frames", "stderr", "v.mp4"}));
}

TEST_F(RenderSequence, BadSequenceOptionsAreExit2WithOneLine) {
  const std::string still = std::string(FX_SOURCE_DIR) + "/graphs/examples/mandelbulb.json";
  const std::vector<std::pair<std::string, std::string>> cases{
      {kMorph + " -o f_%04d.png --frames 9-3", "--frames 9-3: the last frame comes before the first"},
      {kMorph + " -o f_%04d.png --frames 1-x", "--frames 1-x: expected FIRST-LAST[:STEP] or one frame number"},
      {kMorph + " -o f_%04d.png --shard 4/4", "--shard 4/4: expected 0 <= I < N"},
      {kMorph + " -o out.png --frames 0-3", "renders several frames: the output needs a %04d pattern"},
      {kMorph + " -o f_%04d.png --shard 0/2 --video v.mp4", "--video with --shard"},
      {kMorph + " -o f_%04d_%s.png", "an output pattern holds one %d or %04d field and no other %"},
      {still + " -o f_%04d.png", "the graph has no animation: say which frames to render with --frames A-B"},
      {still + " -o out.png --resume", "--resume without a FILE skips complete frames of a sequence"},
  };
  for (const auto& [args, message] : cases) {
    Outcome r = fxplorer("render " + args + " --size 8x8");
    EXPECT_EQ(r.code, 2) << args;
    EXPECT_NE(r.err.find(message), std::string::npos) << args << "\n" << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
  EXPECT_FALSE(fs::exists(dir_ / "f_0000.png"));
}

TEST_F(RenderSequence, VideoHasTheFramesAndTheGraphsRate) {
  Outcome r =
      fxplorer("render " + kMorph + " -o frames/f_%04d.png --frames 0-7 --size 33x19 --samples 1 -q --video seq.mp4");
  ASSERT_EQ(r.code, 0) << r.err;
  ASSERT_EQ(sh("ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames,r_frame_rate,"
               "pix_fmt,codec_name,width -of default=nw=1 seq.mp4 >probe.txt")
                .code,
            0);
  const std::string probe = fx::test::read_file_bytes(dir_ / "probe.txt");
  EXPECT_NE(probe.find("codec_name=h264"), std::string::npos) << probe;
  EXPECT_NE(probe.find("pix_fmt=yuv420p"), std::string::npos) << probe;
  EXPECT_NE(probe.find("width=34"), std::string::npos) << "odd sides padded to even: " << probe;
  EXPECT_NE(probe.find("r_frame_rate=30/1"), std::string::npos) << probe;
  EXPECT_NE(probe.find("nb_read_frames=8"), std::string::npos) << probe;

  // The folder command finds the sequence and reads the rate from the frames' graph.
  r = fxplorer("video frames -o again.mkv --fps 12 -q");
  ASSERT_EQ(r.code, 0) << r.err;
  ASSERT_EQ(sh("ffprobe -v error -show_entries stream=r_frame_rate -of default=nw=1 again.mkv >probe2.txt").code, 0);
  EXPECT_NE(fx::test::read_file_bytes(dir_ / "probe2.txt").find("r_frame_rate=12/1"), std::string::npos);

  // A gap is named; a missing ffmpeg is one clear line and exit 1, with nothing written.
  fs::remove(dir_ / "frames" / "f_0003.png");
  r = fxplorer("video frames -o gap.mp4");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("frame 3 is missing"), std::string::npos) << r.err;
  fs::create_directories(dir_ / "empty_path");
  r = sh("PATH=" + (dir_ / "empty_path").string() + " " + FX_BINARY + " render " + kMorph +
         " -o f_%04d.png --frames 0 --size 8x8 -q --video none.mp4");
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("ffmpeg not found on PATH"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "none.mp4"));
  EXPECT_FALSE(fs::exists(dir_ / "f_0000.png")) << "refused before rendering";
}

}  // namespace
