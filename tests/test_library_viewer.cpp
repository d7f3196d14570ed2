// SPDX-License-Identifier: MIT
// The Library panel through the real UI (tests/viewer/library.replay) at 1920x1080 under Xvfb:
// typing right after Ctrl+L filters, a click on a node's thumbnail adds it, a click on a graph's
// opens it, and the thumbnails rendered on the way are in the (test's own) cache.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>

#include <nlohmann/json.hpp>

#include "model/library_index.h"
#include "render_test_support.h"
#include "test_support.h"

namespace {

namespace fs = std::filesystem;

TEST(LibraryViewer, ReplayFiltersAddsANodeAndOpensAGraph) {
  ASSERT_EQ(std::system("command -v xvfb-run >/dev/null 2>&1"), 0) << "xvfb-run is missing: scripts/install-deps.sh";
  const fs::path dir = fs::temp_directory_path() / ("fx_library_viewer_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir / "work");
  fs::copy_file(FX_SOURCE_DIR "/tests/viewer/connect.json", dir / "work" / "g.json");
  // Config, state, data and cache beside the work folder: nothing of the user's is read or written.
  std::string env;
  for (const char* var : {"XDG_CONFIG_HOME", "XDG_STATE_HOME", "XDG_DATA_HOME", "XDG_CACHE_HOME"})
    env += std::string(var) + "='" + (dir / var).string() + "' ";
  // The replay's `sleep` becomes a wait for the node's thumbnail in the cache, so the check does
  // not depend on how fast this machine renders it.
  std::string key;
  for (const auto& e : fx::editor::list_node_entries(fx::test::builtin_library(), fx::editor::kThumbnailWidth,
                                                     fx::editor::kThumbnailHeight))
    if (e.node_type == "quaternion_julia") key = e.key;
  ASSERT_FALSE(key.empty());
  std::string replay = fx::test::read_file_bytes(FX_SOURCE_DIR "/tests/viewer/library.replay");
  const auto sleep_at = replay.find("sleep 8");
  ASSERT_NE(sleep_at, std::string::npos);
  replay.replace(sleep_at, 7,
                 "wait-file " + (dir / "XDG_CACHE_HOME" / "fxplorer" / "thumbnails" / (key + ".png")).string());
  std::ofstream(dir / "work" / "library.replay") << replay;
  const std::string cmd = "cd '" + (dir / "work").string() + "' && " + env +
                          "timeout 240 xvfb-run -a -s '-screen 0 1920x1080x24' '" FX_BINARY
                          "' view g.json --size 1920x1080 --samples 2 --no-previews --replay library.replay"
                          " > stdout.txt 2> stderr.txt";
  const int rc = std::system(cmd.c_str());
  const std::string log = fx::test::read_file_bytes(dir / "work" / "stderr.txt");
  ASSERT_TRUE(WIFEXITED(rc) && WEXITSTATUS(rc) == 0) << log;

  // "quaternion_j" typed right after Ctrl+L; the Nodes tab's first thumbnail is the quaternion Julia.
  EXPECT_NE(log.find("added quaternion_julia (quaternion_julia)"), std::string::npos) << log;
  const auto saved = nlohmann::json::parse(fx::test::read_file_bytes(dir / "work" / "g.json"));
  bool added = false;
  for (const auto& n : saved["nodes"]) added = added || n["type"] == "quaternion_julia";
  EXPECT_TRUE(added) << saved.dump(2);

  // "sierp" retyped, the Examples tab: its first match (sorted by path) opens.
  // A shipped example opens as a read-only template (Ctrl+S saves a copy; model/new_graph.h).
  EXPECT_NE(log.find("opened the example sierpinski-dive.json as a template"), std::string::npos) << log;

  // The thumbnails the grid showed were rendered into the cache, as `fxplorer thumbnails` would.
  size_t cached = 0;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir / "XDG_CACHE_HOME" / "fxplorer" / "thumbnails", ec))
    cached += e.path().extension() == ".png";
  EXPECT_GE(cached, 1u) << log;
  EXPECT_TRUE(fs::exists(dir / "XDG_CACHE_HOME" / "fxplorer" / "thumbnails" / (key + ".png")));
  // Rendered off the UI thread (editor/viewer/thumbnail_worker.h), each shown at one sample first.
  std::smatch m;
  ASSERT_TRUE(std::regex_search(log, m,
                                std::regex(R"(library: (\d+) thumbnails rendered on the worker \(each shown first )"
                                           R"(at one sample: (\d+)\), 0 failed)")))
      << log;
  EXPECT_GE(std::stoi(m[1]), 1) << log;
  EXPECT_GE(std::stoi(m[2]), std::stoi(m[1])) << log;
  fs::remove_all(dir);
}

}  // namespace
