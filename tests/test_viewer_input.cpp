// SPDX-License-Identifier: MIT
// The viewer's input through the real window under Xvfb at a forced slow frame (--frame-ms 150):
// 0 ms taps and typed text all land (the input queue), keys go to the panel under the mouse,
// the close prompt's D closes the window without reaching the camera, Escape closes menus, and
// an edit is in the recovery file within two seconds (checked with SIGKILL).
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>

#include "fx/image_io.h"

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

bool have_xvfb() { return std::system("command -v xvfb-run >/dev/null 2>&1") == 0; }

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

struct ViewerRun {
  fs::path dir;
  int rc = -1;
  std::string log;
};

// A fresh folder holding g.json (a copy of `graph`) and XDG folders of its own.
fs::path scratch(const std::string& name, const std::string& graph) {
  fs::path dir = fs::temp_directory_path() / ("fx_viewer_input_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir / "xdg");
  fs::copy_file(graph, dir / "g.json");
  return dir;
}

std::string viewer_command(const fs::path& dir, const std::string& args) {
  return "cd '" + dir.string() + "' && XDG_CONFIG_HOME='" + (dir / "xdg" / "config").string() + "' XDG_STATE_HOME='" +
         (dir / "xdg" / "state").string() +
         "' timeout 240 xvfb-run -a -s '-screen 0 1280x800x24' '" FX_BINARY
         "' view g.json --size 960x540 --samples 2 " +
         args + " > stdout.txt 2> stderr.txt";
}

// tests/viewer/REPLAY on a copy of `graph` at 960x540, every frame at least 150 ms long.
ViewerRun replay(const std::string& name, const std::string& graph, const std::string& extra = "") {
  ViewerRun run;
  run.dir = scratch(name, graph);
  const int rc =
      std::system(viewer_command(run.dir, "--frame-ms 150 " + extra + " --replay '" FX_SOURCE_DIR "/tests/viewer/" +
                                              name + ".replay'")
                      .c_str());
  run.rc = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  run.log = read_text(run.dir / "stderr.txt");
  return run;
}

const std::string kMandelbulb = FX_SOURCE_DIR "/graphs/examples/mandelbulb.json";
const std::string kConnect = FX_SOURCE_DIR "/tests/viewer/connect.json";

nlohmann::json saved(const ViewerRun& run) { return nlohmann::json::parse(read_text(run.dir / "g.json")); }

int count_of(const std::string& text, const std::string& what) {
  int n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

bool has_type(const nlohmann::json& g, const std::string& type) {
  for (const auto& n : g["nodes"])
    if (n["type"] == type) return true;
  return false;
}

// Ctrl+D twice, Delete, V four times and Ctrl+S, each a 0 ms tap on a 150 ms frame: all land.
TEST(ViewerInput, ReplayZeroMsTapsAllLand) {
  ASSERT_TRUE(have_xvfb()) << "xvfb-run is missing: scripts/install-deps.sh installs it";
  ViewerRun run = replay("quick_taps", kMandelbulb);
  ASSERT_EQ(run.rc, 0) << run.log;
  EXPECT_NE(run.log.find("saved g.json"), std::string::npos) << "Ctrl+S saved:\n" << run.log;
  EXPECT_EQ(saved(run)["nodes"].size(), 6u) << "two duplicates, one deleted:\n" << saved(run).dump(1);
  EXPECT_EQ(count_of(run.log, "fly camera"), 2) << run.log;
  EXPECT_EQ(count_of(run.log, "orbit camera"), 2) << run.log;
  fs::remove_all(run.dir);
}

// F2 over a node, its new id typed at once, Enter: the node and its links carry the new id into
// the saved file; a taken id is refused in one status line and changes nothing.
TEST(ViewerInput, ReplayF2RenamesTheNodeUnderTheMouse) {
  ASSERT_TRUE(have_xvfb()) << "xvfb-run is missing: scripts/install-deps.sh installs it";
  ViewerRun run = replay("rename", kMandelbulb);
  ASSERT_EQ(run.rc, 0) << run.log;
  const auto g = saved(run);
  bool hero = false, bulb = false, linked = false;
  for (const auto& n : g["nodes"]) hero |= n["id"] == "hero", bulb |= n["id"] == "bulb";
  for (const auto& l : g["links"]) linked |= l["from"] == "hero.out" && l["to"] == "render.scene";
  EXPECT_TRUE(hero && !bulb && linked) << g.dump(1) << "\n" << run.log;
  EXPECT_NE(run.log.find("a node 'paint' already exists"), std::string::npos) << run.log;
  for (const auto& n : g["nodes"]) EXPECT_NE(n["id"], "paint_2");
  fs::remove_all(run.dir);
}

// A three-line body typed into the code editor in one burst arrives whole, newlines included;
// F over the picture then frames the fractal instead of typing "f".
TEST(ViewerInput, ReplayTypedTextKeepsItsNewlinesAndFOverThePictureFrames) {
  ASSERT_TRUE(have_xvfb()) << "xvfb-run is missing: scripts/install-deps.sh installs it";
  ViewerRun run = replay("type_code_then_frame", kConnect, "--no-previews");
  ASSERT_EQ(run.rc, 0) << run.log;
  EXPECT_NE(run.log.find("framed a radius of"), std::string::npos) << "F over the picture framed:\n" << run.log;
  std::string body;
  const auto g = saved(run);
  for (const auto& n : g["nodes"])
    if (n["type"] == "code") body = n["code"]["body"].get<std::string>();
  EXPECT_EQ(body, "return vec3(1.0,\n0.1,\n0.1) * $amount;") << g.dump(1);
  fs::remove_all(run.dir);
}

// After a slider drag (ImGui's focus in the inspector) Tab and Space over the canvas go to the
// canvas: Tab answers for the selected node, Space opens the add menu.
TEST(ViewerInput, ReplayKeysGoToThePanelUnderTheMouse) {
  ASSERT_TRUE(have_xvfb()) << "xvfb-run is missing: scripts/install-deps.sh installs it";
  ViewerRun run = replay("route_by_hover", kConnect, "--no-previews");
  ASSERT_EQ(run.rc, 0) << run.log;
  EXPECT_NE(run.log.find("'ball' is not a group: Tab enters a group node"), std::string::npos)
      << "Tab over the canvas went to the canvas:\n"
      << run.log;
  const auto g = saved(run);
  EXPECT_TRUE(has_type(g, "sphere_fold")) << "Space over the canvas opened the add menu:\n" << g.dump(1);
  EXPECT_NE(g["nodes"][0]["params"]["radius"], 1.0) << "the slider drag landed";
  fs::remove_all(run.dir);
}

// Ctrl+Q on a modified graph, D: discarded, and the window closes at once (the D never moved the
// camera, which would mark the graph modified again and keep the window open).
TEST(ViewerInput, ReplayDiscardKeyInTheClosePromptClosesTheWindow) {
  ASSERT_TRUE(have_xvfb()) << "xvfb-run is missing: scripts/install-deps.sh installs it";
  ViewerRun run = replay("discard_and_close", kMandelbulb);
  ASSERT_EQ(run.rc, 0) << run.log;
  EXPECT_NE(run.log.find("discarded the unsaved changes"), std::string::npos) << run.log;
  EXPECT_FALSE(fs::exists(run.dir / "still_open.png")) << "the window stayed open after D:\n" << run.log;
  EXPECT_EQ(read_text(run.dir / "g.json"), read_text(kMandelbulb)) << "discarded, not saved";
  fs::remove_all(run.dir);
}

// Escape closes the add menu (the typing after it adds nothing) and the File menu.
TEST(ViewerInput, ReplayEscapeClosesTheAddMenuAndTheMainMenu) {
  ASSERT_TRUE(have_xvfb()) << "xvfb-run is missing: scripts/install-deps.sh installs it";
  ViewerRun run = replay("escape_closes_menus", kConnect, "--no-previews");
  ASSERT_EQ(run.rc, 0) << run.log;
  const auto g = saved(run);
  EXPECT_TRUE(has_type(g, "sphere_fold")) << "the first add menu added:\n" << g.dump(1);
  EXPECT_FALSE(has_type(g, "box_fold")) << "Escape closed the second add menu:\n" << g.dump(1);
  const fx::Image before = fx::read_image(run.dir / "before_menu.png"), menu = fx::read_image(run.dir / "menu.png"),
                  closed = fx::read_image(run.dir / "menu_closed.png");
  auto differs = [](const fx::Image& a, const fx::Image& b) {  // the File menu's area
    double d = 0;
    for (int y = 22; y < 120; ++y)
      for (int x = 0; x < 150; ++x)
        for (int c = 0; c < 3; ++c) d += std::abs(a.pixel(x, y)[c] - b.pixel(x, y)[c]);
    return d / (98 * 150 * 3);
  };
  EXPECT_GT(differs(before, menu), 0.05) << "the File menu opened";
  EXPECT_LT(differs(before, closed), 0.02) << "Escape closed it";
  fs::remove_all(run.dir);
}

// An edit is in the recovery file within 2 s: duplicate the bulb twice and undo once (the undo's
// status line marks the last edit's moment on stderr), SIGKILL the viewer 2 s later (the replay
// would go on for 8 s); the recovery file holds the graph after the undo.
TEST(ViewerInput, AutosaveWritesTheEditWithinTwoSecondsOfIt) {
  ASSERT_TRUE(have_xvfb()) << "xvfb-run is missing: scripts/install-deps.sh installs it";
  fs::path dir = scratch("autosave", kMandelbulb);
  std::ofstream(dir / "edit.replay") << "wait 3\nmove 235 354\ndown left\nup left\nwait 2\nkey d ctrl\nwait 1\n"
                                        "key d ctrl\nwait 1\nkey z ctrl\nsleep 8\n";
  const fs::path recovery_dir = dir / "xdg" / "state" / "fxplorer" / "recovery";
  std::thread viewer([&] { std::system(viewer_command(dir, "--replay edit.replay").c_str()); });
  // The moment of the last edit: its status line on stderr (written at once, unbuffered).
  Clock::time_point edited{};
  for (int i = 0; i < 12000 && edited == Clock::time_point{}; ++i) {
    if (read_text(dir / "stderr.txt").find("fxplorer view: undo ") != std::string::npos) edited = Clock::now();
    else std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  std::this_thread::sleep_until(edited + std::chrono::milliseconds(2000));
  long pid = 0;
  std::string recovered;
  std::error_code ec;
  for (auto it = fs::directory_iterator(recovery_dir, ec); !ec && it != fs::directory_iterator(); it.increment(ec)) {
    // The finished file, not the writer's temporary: only recovery-<pid>.json is ever offered.
    const std::string name = it->path().filename().string();
    if (name.rfind("recovery-", 0) != 0 || it->path().extension() != ".json") continue;
    const auto j = nlohmann::json::parse(read_text(it->path()), nullptr, false);
    if (j.is_object() && j.contains("pid")) pid = j["pid"].get<long>(), recovered = j["graph"].get<std::string>();
  }
  if (pid > 0) ::kill(static_cast<pid_t>(pid), SIGKILL);  // else the replay ends by itself
  viewer.join();
  ASSERT_NE(edited, Clock::time_point{}) << "the replay's undo never ran:\n" << read_text(dir / "stderr.txt");
  ASSERT_GT(pid, 0) << "no recovery file 2 s after the edit:\n" << read_text(dir / "stderr.txt");
  const auto g = nlohmann::json::parse(recovered, nullptr, false);
  ASSERT_TRUE(g.is_object()) << recovered;
  EXPECT_EQ(g["nodes"].size(), 6u) << "the bulb and one duplicate (after the undo):\n" << recovered;
  fs::remove_all(dir);
}

}  // namespace
