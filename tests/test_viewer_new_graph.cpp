// SPDX-License-Identifier: MIT
// Issue 26's new-graph and read-only-example tests, through the real UI under Xvfb: a shipped
// example opens as a template that Ctrl+S never writes over, File > New (Ctrl+N) goes through
// the unsaved-changes prompt, and `fxplorer view missing.json` starts a new graph there.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "fx/graph_io.h"
#include "test_support.h"
#include "viewer_process.h"

namespace {

namespace fs = std::filesystem;

struct Scratch {
  fs::path dir, xdg;
  explicit Scratch(const std::string& name)
      : dir(fs::temp_directory_path() / ("fx_viewer_" + name + "_" + std::to_string(::getpid()))),
        xdg(dir.string() + "-xdg") {
    fs::remove_all(dir);
    fs::remove_all(xdg);
    fs::create_directories(dir);
  }
  ~Scratch() {
    fs::remove_all(dir);
    fs::remove_all(xdg);
  }
};

TEST(ViewerNewGraph, ReplayExamplesAreReadOnlyTemplatesAndNewAsksFirst) {
  ASSERT_EQ(std::system("command -v xvfb-run >/dev/null 2>&1"), 0) << "scripts/install-deps.sh installs xvfb";
  Scratch s("new_graph");
  const fs::path example = FX_SOURCE_DIR "/graphs/examples/mandelbulb.json";
  const std::string before = fx::test::file_text(example);
  std::string log;
  const int rc = fx::test::run_view_in(s.dir, s.xdg,
                                       "'" + example.string() +
                                           "' --size 960x540 --samples 2 --replay '" FX_SOURCE_DIR
                                           "/tests/viewer/new_and_examples.replay'",
                                       log, "1280x800x24");
  ASSERT_EQ(rc, 0) << log;
  EXPECT_EQ(fx::test::file_text(example), before) << "Ctrl+S wrote over the shipped example";
  EXPECT_NE(log.find("as a template"), std::string::npos) << log;
  const fs::path user = s.xdg / "data/fxplorer/graphs";
  const std::string copy = fx::test::file_text(user / "mandelbulb.json");
  EXPECT_NE(copy.find("\"type\": \"torus\""), std::string::npos) << "the edited copy went to My graphs:\n" << log;
  EXPECT_NE(log.find("kept the unsaved changes"), std::string::npos) << "Ctrl+N with an edit asked first:\n" << log;
  const std::string untitled = fx::test::file_text(user / "untitled.json");
  EXPECT_NE(untitled.find("\"type\": \"cylinder\""), std::string::npos) << "Save on the prompt saved the new graph\n"
                                                                        << log;
  EXPECT_NE(untitled.find("\"type\": \"sphere\""), std::string::npos) << "it started from the template:\n" << untitled;
  EXPECT_EQ(copy.find("\"type\": \"cylinder\""), std::string::npos) << "the new graph is not the copy";
  EXPECT_NE(log.rfind("a new graph"), std::string::npos) << log;
}

TEST(ViewerNewGraph, ViewOfAMissingFileStartsANewGraphThatCtrlSCreates) {
  ASSERT_EQ(std::system("command -v xvfb-run >/dev/null 2>&1"), 0) << "scripts/install-deps.sh installs xvfb";
  Scratch s("missing_file");
  {
    std::ofstream replay(s.dir / "save.replay");
    replay << "wait 3\nkey s ctrl\nwait 3\n";
  }
  std::string log;
  ASSERT_EQ(fx::test::run_view_in(s.dir, s.xdg, "fresh.json --size 640x360 --samples 1 --replay save.replay", log,
                                  "1280x800x24"),
            0)
      << log;
  EXPECT_NE(log.find("does not exist yet"), std::string::npos) << log;
  const fx::Graph g = fx::load_graph_file(s.dir / "fresh.json", fx::test::builtin_library());
  EXPECT_EQ(g.title, "fresh");
  EXPECT_NE(g.find("shape"), nullptr) << "the template's sphere";
  // A missing folder is refused before a window opens, as every writing command does.
  EXPECT_EQ(fx::test::run_view_in(s.dir, s.xdg, "no/such/dir/g.json --frames 1", log, "1280x800x24"), 2) << log;
  EXPECT_NE(log.find("does not exist"), std::string::npos) << log;
}

}  // namespace
