// SPDX-License-Identifier: MIT
// Every command that writes, on a disk that fills up: exit 1, one line on stderr naming the file
// and the OS error, the previous file byte for byte, no temporary file left (atomic_write.h).
//
// Two disks, each a test of its own: a real full one (a 256 KiB tmpfs mounted over the folder,
// which needs root, as CI has; elsewhere that test is skipped, saying why), and a write failure
// injected with FX_INJECT_WRITE_FAILURE (every fxplorer write fails with ENOSPC after 512 bytes),
// which runs everywhere, so the point is proven without root too.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/mount.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "fx/graph_io.h"
#include "fx/image.h"
#include "fx/image_io.h"
#include "test_support.h"

namespace {

namespace fs = std::filesystem;

const std::string kBulb = std::string(FX_SOURCE_DIR) + "/graphs/examples/mandelbulb.json";
const std::string kMorph = std::string(FX_SOURCE_DIR) + "/graphs/animations/mandelbulb-power-morph.json";
constexpr long long kInjectedBytes = 512;  // every output below is larger

enum class Disk { Tmpfs, Injected };

struct WriteCase {
  std::string name;
  std::map<std::string, std::string> old_files;  // on the disk before the command: must stay as they are
  std::string target;                            // the file the one line must name
  std::function<std::string(const fs::path& disk, const fs::path& outside)> args;
  // Pages left free on the tmpfs: 1 makes a write stop half-way (each of these outputs is over
  // 4 KiB); 0 for the small outputs, whose first write fails.
  int free_pages = 1;
};

std::vector<WriteCase> write_cases() {
  const std::string still = " --size 160x90 --samples 1 -q";
  auto render = [&](const std::string& file, const std::string& extra) {
    return WriteCase{
        "render " + file + extra, {{file, "previous picture\n"}}, file, [=](const fs::path& d, const fs::path&) {
          return "render " + kBulb + " -o " + (d / file).string() + extra + still;
        }};
  };
  std::vector<WriteCase> cases{
      render("out.png", ""),
      render("out.png", " --format png16"),
      render("out.exr", ""),
      render("out.tif", ""),
      render("out.jpg", ""),
      {"frames",
       {{"f_0000.png", "previous frame 0\n"}, {"f_0001.png", "previous frame 1\n"}},
       "f_0000.png",
       [=](const fs::path& d, const fs::path&) {
         return "render " + kMorph + " -o " + (d / "f_%04d.png").string() + " --frames 0-1" + still;
       }},
      {"mesh",
       {{"out.glb", "previous mesh\n"}},
       "out.glb",
       [](const fs::path& d, const fs::path&) {
         return "mesh " + kBulb + " -o " + (d / "out.glb").string() + " --resolution 32 -q";
       }},
      {"compile",
       {{"out.frag", "previous shader\n"}},
       "out.frag",
       [](const fs::path& d, const fs::path&) { return "compile " + kBulb + " -o " + (d / "out.frag").string(); }},
      {"export",
       {{"page.html", "previous page\n"}},
       "page.html",
       [](const fs::path& d, const fs::path&) { return "export " + kBulb + " -o " + (d / "page.html").string(); }},
      {"extract",
       {{"g.json", "previous graph\n"}},
       "g.json",
       [](const fs::path& d, const fs::path& outside) {
         return "extract " + (outside / "carrier.png").string() + " -o " + (d / "g.json").string();
       },
       0},
      {"checkpoint",
       {{"c.ckpt", "previous checkpoint\n"}},
       "c.ckpt",
       [](const fs::path& d, const fs::path& outside) {
         // --stop-after-tiles ends with exit 1 and a line of its own when the checkpoint is
         // written; the write failing must be the one line instead.
         return "render " + kBulb + " -o " + (outside / "x.png").string() + " --size 160x90 --samples 1 --tile 32 " +
                "--checkpoint " + (d / "c.ckpt").string() + " --stop-after-tiles 1 -q";
       }},
  };
  // tidy rewrites the graph in place: a graph whose nodes all sit at 0,0 is untidy.
  nlohmann::json graph = nlohmann::json::parse(fx::test::read_file_bytes(kBulb));
  for (auto& node : graph["nodes"]) node["position"] = {0, 0};
  const std::string untidy = graph.dump(2) + "\n";
  cases.push_back({"tidy",
                   {{"g.json", untidy}},
                   "g.json",
                   [](const fs::path& d, const fs::path&) { return "tidy " + (d / "g.json").string(); },
                   0});
  return cases;
}

class FullDisk : public ::testing::TestWithParam<Disk> {
 protected:
  void SetUp() override {
    std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    std::replace(name.begin(), name.end(), '/', '_');
    root_ = fs::temp_directory_path() / ("fx_full_" + name + "_" + std::to_string(::getpid()));
    fs::remove_all(root_);
    disk_ = root_ / "disk";
    outside_ = root_ / "outside";
    fs::create_directories(disk_);
    fs::create_directories(outside_);
    if (GetParam() == Disk::Tmpfs) {
      if (::geteuid() != 0) GTEST_SKIP() << "mounting a tmpfs needs root; the Injected variant proves the same";
      if (::mount("tmpfs", disk_.c_str(), "tmpfs", MS_NOSUID | MS_NODEV, "size=256k") != 0)
        GTEST_SKIP() << "cannot mount a tmpfs here (" << std::strerror(errno) << "); the Injected variant runs";
      mounted_ = true;
    }
  }
  void TearDown() override {
    if (mounted_) ::umount2(disk_.c_str(), MNT_DETACH);
    fs::remove_all(root_);
  }

  // Fills the tmpfs, then frees `free_pages` pages of it.
  void fill(int free_pages) {
    const fs::path filler = disk_ / "filler";
    const int fd = ::open(filler.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ASSERT_GE(fd, 0);
    const std::string page(4096, 'x');
    while (::write(fd, page.data(), page.size()) > 0) {
    }
    EXPECT_EQ(errno, ENOSPC);
    ::close(fd);
    if (free_pages > 0) fs::resize_file(filler, fs::file_size(filler) - 4096 * static_cast<std::uintmax_t>(free_pages));
  }

  struct Outcome {
    int code = -1;
    std::string err;
  };
  Outcome fxplorer(const std::string& args) const {
    const fs::path err = outside_ / "stderr";
    const std::string inject =
        GetParam() == Disk::Injected ? "FX_INJECT_WRITE_FAILURE=" + std::to_string(kInjectedBytes) + " " : "";
    const int status =
        std::system((inject + "\"" FX_BINARY "\" " + args + " >/dev/null 2>\"" + err.string() + "\"").c_str());
    Outcome out{WIFEXITED(status) ? WEXITSTATUS(status) : -1, fx::test::read_file_bytes(err)};
    fs::remove(err);
    return out;
  }

  fs::path root_, disk_, outside_;
  bool mounted_ = false;
};

TEST_P(FullDisk, EveryWriterFailsWithOneLineAndKeepsTheOldFile) {
  // A render that carries its graph, for extract: made on the ordinary disk, nothing injected.
  ASSERT_EQ(std::system(("\"" FX_BINARY "\" render " + kBulb + " -o " + (outside_ / "carrier.png").string() +
                         " --size 16x9 --samples 1 -q")
                            .c_str()),
            0);
  for (const WriteCase& c : write_cases()) {
    SCOPED_TRACE(c.name);
    for (const auto& e : fs::directory_iterator(disk_)) fs::remove_all(e.path());
    for (const auto& [file, bytes] : c.old_files) std::ofstream(disk_ / file, std::ios::binary) << bytes;
    if (mounted_) fill(c.free_pages);

    const Outcome r = fxplorer(c.args(disk_, outside_));
    EXPECT_EQ(r.code, 1) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "one line:\n" << r.err;
    EXPECT_NE(r.err.find((disk_ / c.target).string() + ": cannot write: No space left on device"), std::string::npos)
        << r.err;
    std::vector<std::string> expected;
    for (const auto& [file, bytes] : c.old_files) {
      expected.push_back(file);
      EXPECT_EQ(fx::test::read_file_bytes(disk_ / file), bytes) << file << " is the previous file, whole";
    }
    if (mounted_) expected.push_back("filler");
    std::sort(expected.begin(), expected.end());
    EXPECT_EQ(fx::test::file_names_in(disk_), expected) << "no temporary file left";
  }
}

INSTANTIATE_TEST_SUITE_P(Disks, FullDisk, ::testing::Values(Disk::Tmpfs, Disk::Injected),
                         [](const ::testing::TestParamInfo<Disk>& info) {
                           return info.param == Disk::Tmpfs ? std::string("Tmpfs") : std::string("Injected");
                         });

// The same writes succeed with room to spare (so the cases above fail for the full disk, not for
// their arguments): each command exits 0 and leaves only its output.
TEST(FullDiskCases, EachCommandWritesItsFileWhenThereIsRoom) {
  const fs::path root = fs::temp_directory_path() / ("fx_room_" + std::to_string(::getpid()));
  fs::remove_all(root);
  const fs::path disk = root / "disk", outside = root / "outside";
  fs::create_directories(disk);
  fs::create_directories(outside);
  ASSERT_EQ(std::system(("\"" FX_BINARY "\" render " + kBulb + " -o " + (outside / "carrier.png").string() +
                         " --size 16x9 --samples 1 -q")
                            .c_str()),
            0);
  for (const WriteCase& c : write_cases()) {
    SCOPED_TRACE(c.name);
    for (const auto& e : fs::directory_iterator(disk)) fs::remove_all(e.path());
    for (const auto& [file, bytes] : c.old_files) std::ofstream(disk / file, std::ios::binary) << bytes;
    const int status = std::system(("\"" FX_BINARY "\" " + c.args(disk, outside) + " >/dev/null 2>&1").c_str());
    // --stop-after-tiles ends with exit 1 by design once its checkpoint is written.
    EXPECT_EQ(WIFEXITED(status) ? WEXITSTATUS(status) : -1, c.name == "checkpoint" ? 1 : 0);
    EXPECT_NE(fx::test::read_file_bytes(disk / c.target), c.old_files.at(c.target)) << "written anew";
    EXPECT_GT(fs::file_size(disk / c.target), static_cast<std::uintmax_t>(kInjectedBytes));
    for (const std::string& name : fx::test::file_names_in(disk)) EXPECT_FALSE(name.starts_with(".")) << name;
  }
  fs::remove_all(root);
}

}  // namespace

namespace {

// What a write leaves must read back, and a damaged checkpoint is bad input (exit 2, one line)
// found before anything is allocated: under a 2 GB address-space limit the 46-byte checkpoint
// claiming 16384x16384 (4 GiB of pixels) is refused for its length, not "out of memory".
TEST(CheckpointFiles, DamagedCheckpointsAreOneLineAndExit2BeforeAllocating) {
  const std::string data = std::string(FX_TEST_DATA_DIR) + "/writes/";
  const fs::path out = fs::temp_directory_path() / ("fx_ckpt_" + std::to_string(::getpid()) + ".png");
  const fs::path err = fs::temp_directory_path() / ("fx_ckpt_" + std::to_string(::getpid()) + ".err");
  const std::vector<std::pair<std::string, std::string>> cases{
      {"checkpoint-claims-16384-squared.ckpt",
       "the checkpoint is truncated: its header claims 4294967342 bytes, the file has 46"},
      {"checkpoint-nan-pixel.ckpt", "the checkpoint's pixel 1,0 is not a finite number"},
  };
  for (const auto& [file, message] : cases) {
    const int status = std::system(("ulimit -v 2000000; \"" FX_BINARY "\" render " + kBulb + " --size 16x9 -o " +
                                    out.string() + " --resume " + data + file + " 2>" + err.string())
                                       .c_str());
    const std::string text = fx::test::read_file_bytes(err);
    EXPECT_EQ(WIFEXITED(status) ? WEXITSTATUS(status) : -1, 2) << text;
    EXPECT_NE(text.find(data + file + ": " + message), std::string::npos) << text;
    EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 1) << text;
    EXPECT_FALSE(fs::exists(out));
  }
  fs::remove(err);
}

}  // namespace

namespace {

// An image never carries more graph than a reader takes back (kMaxGraphFileBytes): a bigger one
// is refused before anything is written, naming the file, rather than written unreadable.
TEST(EmbeddedGraphs, AGraphOverTheReadLimitIsRefusedBeforeWriting) {
  const fs::path dir = fs::temp_directory_path() / ("fx_embed_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  fx::ImageMetadata metadata;
  metadata.graph_json.assign(fx::kMaxGraphFileBytes + 1, ' ');
  try {
    fx::write_image(fx::Image(4, 4), dir / "big.png", fx::ImageFormat::Png, metadata);
    ADD_FAILURE() << "written";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find((dir / "big.png").string() + ": the graph is 67108865 bytes as compact JSON, "
                                                                      "more than the 64 MiB a graph file may be"),
              std::string::npos)
        << e.what();
  }
  EXPECT_TRUE(fx::test::file_names_in(dir).empty());
  // A format that carries no graph takes the same metadata: nothing is embedded.
  fx::write_image(fx::Image(4, 4), dir / "big.tif", fx::ImageFormat::Tiff, metadata);
  EXPECT_EQ(fx::test::file_names_in(dir), std::vector<std::string>{"big.tif"});
  fs::remove_all(dir);
}

}  // namespace
