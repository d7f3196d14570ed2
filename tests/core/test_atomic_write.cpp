// SPDX-License-Identifier: MIT
// The core of "writes that cannot lie" (fx/atomic_write.h) and the checkpoint reader
// (fx/render_checkpoint.h): a write that fails half-way leaves the old file and no temporary;
// a checkpoint is refused for its length before anything is allocated, and for a NaN.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "fx/atomic_write.h"
#include "fx/render_checkpoint.h"

namespace {

namespace fs = std::filesystem;

std::string read_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> names_in(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

class InjectedWriteFailure : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("fx_inject_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "_" +
            std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    fx::inject_write_failure_after(-1);
    fs::remove_all(dir_);
  }
  fs::path dir_;
};

TEST_F(InjectedWriteFailure, AWriteCutShortKeepsTheOldFileAndLeavesNoTemporary) {
  const fs::path file = dir_ / "graph.json";
  fx::write_file_atomically(file, "previous");
  fx::inject_write_failure_after(10);  // the disk fills after 10 of the 26 bytes
  try {
    fx::write_file_atomically(file, "twenty-six bytes of a file");
    FAIL() << "expected the write to fail";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), file.string() + ": cannot write: " + std::strerror(ENOSPC));
  }
  EXPECT_EQ(read_bytes(file), "previous");
  EXPECT_EQ(names_in(dir_), std::vector<std::string>{"graph.json"});
  // The budget is spent: even one byte fails now; turned off, writes work again.
  EXPECT_THROW(fx::write_file_atomically(dir_ / "other", "x"), std::runtime_error);
  fx::inject_write_failure_after(-1);
  fx::write_file_atomically(file, "twenty-six bytes of a file");
  EXPECT_EQ(read_bytes(file), "twenty-six bytes of a file");
}

TEST_F(InjectedWriteFailure, AVerifierThatRefusesTheFileKeepsTheOldOne) {
  const fs::path file = dir_ / "out.bin";
  fx::write_file_atomically(file, "previous");
  EXPECT_THROW(fx::write_atomically(
                   file, [](const fs::path& tmp) { std::ofstream(tmp) << "short"; },
                   [&](const fs::path&) { fx::throw_write_error(file, "the file on disk has 5 of its 9 bytes"); }),
               std::runtime_error);
  EXPECT_EQ(read_bytes(file), "previous");
  EXPECT_EQ(names_in(dir_), std::vector<std::string>{"out.bin"});
  // A writer that never made the file is a failure too, not a rename of nothing.
  EXPECT_THROW(fx::write_atomically(file, [](const fs::path&) {}), std::runtime_error);
  EXPECT_EQ(read_bytes(file), "previous");
}

// ---- checkpoints

const fs::path kData = fs::path(FX_TEST_DATA_DIR) / "writes";

std::string decode_error(const std::string& bytes) {
  try {
    (void)fx::decode_checkpoint(bytes);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

// 46 bytes (the header alone) claiming a 16384x16384 picture: refused for its length; before,
// the 4 GiB picture was allocated first.
// `-o /dev/stdout` and FIFOs: the bytes go to the pipe, which stays a pipe (a rename would have put
// a regular file in its place: as root, in place of /dev/stdout). Through a symlink too, as
// /dev/stdout is one.
TEST(AtomicWrite, APipeIsWrittenToNotReplaced) {
  const fs::path dir = fs::temp_directory_path() / ("fx_fifo_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  ASSERT_EQ(::mkfifo((dir / "pipe").c_str(), 0600), 0) << std::strerror(errno);
  fs::create_symlink(dir / "pipe", dir / "link");
  std::string received;
  std::thread reader([&] {
    const int fd = ::open((dir / "pipe").c_str(), O_RDONLY);
    char buffer[256];
    for (ssize_t n; fd >= 0 && (n = ::read(fd, buffer, sizeof buffer)) > 0;) received.append(buffer, n);
    if (fd >= 0) ::close(fd);
  });
  EXPECT_NO_THROW(fx::write_file_atomically(dir / "link", "a shader\n"));
  reader.join();
  EXPECT_EQ(received, "a shader\n");
  EXPECT_TRUE(fs::is_fifo(fs::symlink_status(dir / "pipe"))) << "still a pipe";
  EXPECT_TRUE(fs::is_symlink(fs::symlink_status(dir / "link"))) << "still a symlink";
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator{}), 2) << "no temporary left";
  fs::remove_all(dir);
}

TEST(CheckpointValidation, AHeaderClaimingMoreThanTheFileIsRefusedBeforeAllocating) {
  const std::string bytes = read_bytes(kData / "checkpoint-claims-16384-squared.ckpt");
  ASSERT_EQ(bytes.size(), 46u);
  EXPECT_EQ(fx::checkpoint_file_size(bytes), 46u + 16384ull * 16384ull * 16ull);
  EXPECT_EQ(decode_error(bytes), "the checkpoint is truncated: its header claims " +
                                     std::to_string(46ull + 16384ull * 16384ull * 16ull) + " bytes, the file has 46");
}

TEST(CheckpointValidation, ANaNPixelIsRefused) {
  const std::string bytes = read_bytes(kData / "checkpoint-nan-pixel.ckpt");
  EXPECT_EQ(decode_error(bytes), "the checkpoint's pixel 1,0 is not a finite number");
  // The same file with the NaN made a number is a checkpoint.
  fx::RenderCheckpoint whole = [&] {
    std::string fixed = bytes;
    const float one = 1.0f;
    std::memcpy(fixed.data() + fixed.size() - 16 + 4, &one, sizeof one);  // pixel 1's green
    return fx::decode_checkpoint(fixed);
  }();
  EXPECT_EQ(whole.image.width, 2);
}

TEST(CheckpointValidation, InfinityAndTrailingBytesAreRefused) {
  fx::RenderCheckpoint c;
  c.image = fx::Image(2, 2);
  c.pending.push_back({0, 0, 2, 2});
  const std::string good = fx::encode_checkpoint(c);
  EXPECT_EQ(decode_error(good), "");
  c.image.rgba[5] = std::numeric_limits<float>::infinity();
  EXPECT_EQ(decode_error(fx::encode_checkpoint(c)), "the checkpoint's pixel 1,0 is not a finite number");
  EXPECT_NE(decode_error(good + "x").find("the checkpoint has trailing bytes"), std::string::npos);
  EXPECT_NE(decode_error(good.substr(0, 30)).find("the checkpoint is truncated"), std::string::npos);
}

}  // namespace
