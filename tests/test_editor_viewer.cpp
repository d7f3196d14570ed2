// SPDX-License-Identifier: MIT
// The viewer in a real window under Xvfb: screenshots of the whole window, hot reload, and
// scripted input (replay files in tests/viewer/) through the real UI.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <regex>
#include <sstream>
#include <thread>

#include <signal.h>

#include <nlohmann/json.hpp>

#include "fx/image_io.h"
#include "model/bake_schedule.h"

namespace {

namespace fs = std::filesystem;

bool have_xvfb() { return std::system("command -v xvfb-run >/dev/null 2>&1") == 0; }

// The viewer's XDG config and state folders for a test run in `dir`: beside it, not inside, so
// a test that lists `dir` (the file browser) sees only its own files.
fs::path xdg_home(const fs::path& dir) { return dir.string() + "-xdg"; }

fs::path scratch(const std::string& name) {
  fs::path dir = fs::temp_directory_path() / ("fx_viewer_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::remove_all(xdg_home(dir));
  fs::create_directories(dir);
  return dir;
}

// Waits up to 2 minutes for a file the viewer writes (a screenshot: renamed into place whole).
bool wait_for_file(const fs::path& p) {
  for (int i = 0; i < 1200 && !fs::exists(p); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(100));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  return fs::exists(p);
}

// Runs `fxplorer view ARGS` under Xvfb in `dir`; returns the exit code, stderr in `log`. The
// viewer's config (recent files) and state (recovery files) live in `dir`, not the user's home.
int run_viewer(const fs::path& dir, const std::string& args, std::string& log) {
  std::string cmd = "cd '" + dir.string() + "' && XDG_CONFIG_HOME='" + (xdg_home(dir) / "config").string() +
                    "' XDG_STATE_HOME='" + (xdg_home(dir) / "state").string() +
                    "' timeout 240 xvfb-run -a -s '-screen 0 1280x800x24' '" FX_BINARY "' view " + args +
                    " > stdout.txt 2> stderr.txt";
  int rc = std::system(cmd.c_str());
  std::ifstream in(dir / "stderr.txt");
  std::stringstream s;
  s << in.rdbuf();
  log = s.str();
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

struct RegionStats {
  double mean[3] = {0, 0, 0};
  double stddev = 0;  // of luminance
  double dark = 0;    // fraction of pixels with luminance < 0.2
};

RegionStats stats(const fx::Image& img, int x0, int y0, int x1, int y1) {
  RegionStats r;
  double sum = 0, sum2 = 0;
  int n = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) {
      const float* p = img.pixel(x, y);
      double l = 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2];
      for (int c = 0; c < 3; ++c) r.mean[c] += p[c];
      sum += l;
      sum2 += l * l;
      r.dark += l < 0.2;
      ++n;
    }
  for (double& m : r.mean) m /= n;
  r.stddev = std::sqrt(std::max(0.0, sum2 / n - (sum / n) * (sum / n)));
  r.dark /= n;
  return r;
}

double mean_abs_diff(const fx::Image& a, const fx::Image& b, int x0, int y0, int x1, int y1) {
  double d = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x)
      for (int c = 0; c < 3; ++c) d += std::abs(a.pixel(x, y)[c] - b.pixel(x, y)[c]);
  return d / ((x1 - x0) * (y1 - y0) * 3.0);
}

// The default layout at 960x540: the node canvas in the bottom 40% (left of the inspector), the
// inspector on the right, the render's frame in the part they leave and the view going on under them.
constexpr int kW = 960, kH = 540;
// The middle of tests/viewer/connect.json's sphere at 960x540: the render's frame is the 653x276
// part left of the inspector and above the canvas, and the sphere sits at its centre (326, 158).
constexpr int kSphereMiddle[4] = {296, 128, 356, 188};
void expect_fractal_and_editor(const fx::Image& img) {
  ASSERT_EQ(img.width, kW);
  ASSERT_EQ(img.height, kH);
  RegionStats fractal = stats(img, 260, 60, 620, 280);
  RegionStats sky = stats(img, 10, 40, 120, 120);
  RegionStats canvas = stats(img, 10, 340, 620, 500);
  EXPECT_GT(fractal.stddev, 0.05) << "the fractal area is flat: no fractal drawn";
  EXPECT_GT(std::abs(fractal.mean[0] - sky.mean[0]) + std::abs(fractal.mean[2] - sky.mean[2]), 0.1)
      << "the fractal area looks like the sky";
  EXPECT_GT(canvas.dark, 0.6) << "no node canvas at the bottom";
  EXPECT_LT(fractal.dark, 0.5);
}

TEST(ViewerWindow, ScreenshotShowsFractalAndEditor) {
  ASSERT_TRUE(have_xvfb()) << "xvfb-run is missing: scripts/install-deps.sh installs it";
  fs::path dir = scratch("shot");
  std::string log;
  int rc = run_viewer(
      dir, "'" FX_SOURCE_DIR "/graphs/examples/mandelbulb.json' --size 960x540 --frames 8 --screenshot window.png",
      log);
  ASSERT_EQ(rc, 0) << log;
  fx::Image img = fx::read_image(dir / "window.png");
  expect_fractal_and_editor(img);
  auto graph = fx::read_embedded_graph(dir / "window.png");
  ASSERT_TRUE(graph.has_value()) << "the screenshot carries the graph";
  EXPECT_NE(graph->find("mandelbulb"), std::string::npos);
  fs::remove_all(dir);
}

TEST(ViewerWindow, HotReloadShowsEditsAndKeepsLastGoodOnBrokenFile) {
  ASSERT_TRUE(have_xvfb()) << "xvfb-run is missing: scripts/install-deps.sh installs it";
  fs::path dir = scratch("reload");
  fs::copy_file(FX_SOURCE_DIR "/graphs/examples/mandelbulb.json", dir / "g.json");
  std::string log;
  int rc = -1;
  std::thread viewer([&] {
    // Full resolution from the first frame after each reload: the screenshots compare pictures,
    // not how far the budgeted refinement got in the time between them.
    rc = run_viewer(
        dir, "g.json --size 960x540 --moving-scale 1 --replay '" FX_SOURCE_DIR "/tests/viewer/hot_reload.replay'", log);
  });
  auto rewrite = [&](const std::string& from, const std::string& to) {
    std::ifstream in(dir / "g.json");
    std::stringstream s;
    s << in.rdbuf();
    std::string text = s.str();
    auto at = text.find(from);
    ASSERT_NE(at, std::string::npos);
    text.replace(at, from.size(), to);
    std::ofstream(dir / "g.json", std::ios::trunc) << text;
  };
  bool before = wait_for_file(dir / "before.png");
  if (before) rewrite("\"power\": 8.0", "\"power\": 2.0");
  std::ofstream(dir / "go_edit") << "";
  bool edited = wait_for_file(dir / "edited.png");
  if (edited) rewrite("\"links\"", "\"links\" [[[");  // a half-written, broken file
  std::ofstream(dir / "go_break") << "";
  viewer.join();
  ASSERT_EQ(rc, 0) << log;
  ASSERT_TRUE(before && edited) << log;
  fx::Image a = fx::read_image(dir / "before.png"), b = fx::read_image(dir / "edited.png"),
            c = fx::read_image(dir / "broken.png");
  expect_fractal_and_editor(a);
  EXPECT_GT(mean_abs_diff(a, b, 200, 40, 640, 290), 0.05) << "the power-2 edit did not show";
  EXPECT_LT(mean_abs_diff(b, c, 200, 40, 640, 290), 0.03) << "the broken file changed the picture";
  EXPECT_NE(log.find("reloaded"), std::string::npos) << log;
  EXPECT_NE(log.find("reload failed"), std::string::npos) << log;
  fs::remove_all(dir);
}

}  // namespace

namespace {

TEST(ViewerWindow, ReplayAddsNodeUndoesRedoesAndSaves) {
  ASSERT_TRUE(have_xvfb()) << "xvfb-run is missing: scripts/install-deps.sh installs it";
  fs::path dir = scratch("replay");
  fs::copy_file(FX_SOURCE_DIR "/graphs/examples/mandelbulb.json", dir / "g.json");
  std::string log;
  int rc =
      run_viewer(dir, "g.json --size 960x540 --replay '" FX_SOURCE_DIR "/tests/viewer/add_undo_redo_save.replay'", log);
  ASSERT_EQ(rc, 0) << log;
  EXPECT_NE(log.find("undo add sphere_fold"), std::string::npos) << log;
  EXPECT_NE(log.find("redo add sphere_fold"), std::string::npos) << log;
  EXPECT_NE(log.find("saved"), std::string::npos) << log;
  std::ifstream in(dir / "g.json");
  std::stringstream s;
  s << in.rdbuf();
  EXPECT_NE(s.str().find("\"type\": \"sphere_fold\""), std::string::npos) << "the redone node was saved:\n" << s.str();
  EXPECT_TRUE(fs::exists(dir / "after.png"));
  fs::remove_all(dir);
}

}  // namespace

namespace {

// Drag-to-connect through the real UI: the replay drags from paint's output port onto
// render.color (the canvas layout of tests/viewer/connect.json in a 960x540 window), saves, then
// undoes. The saved file has the link; the sphere turns red with it and grey again after undo.
TEST(ViewerWindow, ReplayDragConnectsPortsAndUndoRemovesTheLink) {
  ASSERT_TRUE(have_xvfb()) << "xvfb-run is missing: scripts/install-deps.sh installs it";
  fs::path dir = scratch("connect");
  fs::copy_file(FX_SOURCE_DIR "/tests/viewer/connect.json", dir / "g.json");
  std::string log;
  // The replay clicks where the canvas frames the nodes without room for thumbnails.
  int rc = run_viewer(
      dir, "g.json --size 960x540 --no-previews --replay '" FX_SOURCE_DIR "/tests/viewer/connect.replay'", log);
  ASSERT_EQ(rc, 0) << log;
  EXPECT_NE(log.find("undo connect paint -> render.color"), std::string::npos) << log;
  std::ifstream in(dir / "g.json");
  std::stringstream s;
  s << in.rdbuf();
  EXPECT_NE(s.str().find("{\"from\": \"paint.out\", \"to\": \"render.color\"}"), std::string::npos)
      << "the link made by dragging was saved:\n"
      << s.str();
  // The sphere's middle, above the node panel: red once linked, the default grey after undo.
  const fx::Image connected = fx::read_image((dir / "connected.png").string());
  const fx::Image undone = fx::read_image((dir / "undone.png").string());
  RegionStats red = stats(connected, kSphereMiddle[0], kSphereMiddle[1], kSphereMiddle[2], kSphereMiddle[3]);
  RegionStats grey = stats(undone, kSphereMiddle[0], kSphereMiddle[1], kSphereMiddle[2], kSphereMiddle[3]);
  EXPECT_GT(red.mean[0], red.mean[1] + 0.3) << "linked: the solid colour node paints the sphere";
  EXPECT_LT(std::fabs(grey.mean[0] - grey.mean[1]), 0.05) << "undone: back to the default grey albedo";
  fs::remove_all(dir);
}

}  // namespace

namespace {

double camera_distance(const std::string& graph_json) {
  const auto graph = nlohmann::json::parse(graph_json);
  for (const auto& node : graph["nodes"])
    if (node["type"] == "render") {
      const auto& p = node["params"]["camera_position"];
      return std::sqrt(p[0].get<double>() * p[0].get<double>() + p[1].get<double>() * p[1].get<double>() +
                       p[2].get<double>() * p[2].get<double>());
    }
  return -1.0;
}

// Fly into the composed Mandelbox with the keyboard and save: the saved camera is nearer the
// fractal (which sits at the origin), and the file still loads as a graph.
TEST(ViewerWindow, ReplayFliesTowardsTheSurfaceAndSavesTheCamera) {
  ASSERT_TRUE(have_xvfb()) << "xvfb-run is missing: scripts/install-deps.sh installs it";
  fs::path dir = scratch("fly");
  fs::copy_file(FX_SOURCE_DIR "/graphs/composed/mandelbox-from-folds.json", dir / "g.json");
  std::ifstream before_in(dir / "g.json");
  std::stringstream before;
  before << before_in.rdbuf();
  std::string log;
  int rc = run_viewer(dir, "g.json --size 960x540 --replay '" FX_SOURCE_DIR "/tests/viewer/fly_and_save.replay'", log);
  ASSERT_EQ(rc, 0) << log;
  std::ifstream after_in(dir / "g.json");
  std::stringstream after;
  after << after_in.rdbuf();
  const double start = camera_distance(before.str()), end = camera_distance(after.str());
  EXPECT_GT(start, 10.0);
  EXPECT_LT(end, 0.8 * start) << "flying forward must bring the camera nearer: " << start << " -> " << end;
  EXPECT_GT(end, 1.0) << "speed scales with the distance to the surface: no overshoot through the box";
  fs::remove_all(dir);
}

}  // namespace

namespace {

// A scratch folder holding g.json, a copy of the example Mandelbulb.
fs::path scratch_with_mandelbulb(const std::string& name) {
  fs::path dir = scratch(name);
  fs::copy_file(FX_SOURCE_DIR "/graphs/examples/mandelbulb.json", dir / "g.json");
  return dir;
}

// Arguments that replay tests/viewer/NAME on g.json at 960x540. Two samples: once they are in,
// frames stop drawing the fractal, so long replays stay quick on a loaded machine.
std::string replay_args(const std::string& name, const std::string& extra = "") {
  return "g.json --size 960x540 --samples 2 " + extra + " --replay '" FX_SOURCE_DIR "/tests/viewer/" + name + "'";
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Open, Open Recent and drag-and-drop of a modified graph ask first (the replay drives Open and a drop):
// Cancel keeps the edit and the undo history; Discard opens the file without the edit; Save
// writes the edit and then opens.
TEST(ViewerWindow, ReplayOpenWithUnsavedChangesAsksFirst) {
  ASSERT_TRUE(have_xvfb()) << "xvfb-run is missing: scripts/install-deps.sh installs it";
  fs::path dir = scratch_with_mandelbulb("open_unsaved");
  std::string log;
  int rc = run_viewer(dir, replay_args("open_unsaved.replay"), log);
  ASSERT_EQ(rc, 0) << log;
  const auto kept = log.find("kept the unsaved changes");
  ASSERT_NE(kept, std::string::npos) << "Cancel on the prompt:\n" << log;
  EXPECT_EQ(log.rfind("opened", kept), std::string::npos) << "nothing was opened before Cancel:\n" << log;
  EXPECT_NE(log.find("undo add sphere_fold", kept), std::string::npos) << "the undo history survived Cancel:\n" << log;
  EXPECT_NE(log.find("discarded the unsaved changes"), std::string::npos) << log;
  const std::string saved = read_text(dir / "g.json");
  EXPECT_NE(saved.find("\"type\": \"sphere_fold\""), std::string::npos) << "the edit kept by Cancel was saved:\n"
                                                                        << saved;
  EXPECT_EQ(saved.find("\"type\": \"box_fold\""), std::string::npos) << "the discarded edit is gone:\n" << saved;
  EXPECT_NE(saved.find("\"type\": \"torus\""), std::string::npos) << "Save on the prompt wrote the edit:\n" << saved;
  EXPECT_NE(saved.find("\"type\": \"cylinder\""), std::string::npos) << "Cancel on a dropped file kept the edit:\n"
                                                                     << saved;
  EXPECT_NE(log.find("kept the unsaved changes", kept + 1), std::string::npos) << "a dropped file asked too:\n" << log;
  fs::remove_all(dir);
}

std::array<double, 3> saved_camera(const std::string& graph_json) {
  const auto graph = nlohmann::json::parse(graph_json);
  for (const auto& node : graph["nodes"])
    if (node["type"] == "render") {
      const auto& p = node["params"]["camera_position"];
      return {p[0].get<double>(), p[1].get<double>(), p[2].get<double>()};
    }
  return {0, 0, 0};
}

double distance(const std::array<double, 3>& a, const std::array<double, 3>& b) {
  double d = 0;
  for (int i = 0; i < 3; ++i) d += (a[i] - b[i]) * (a[i] - b[i]);
  return std::sqrt(d);
}

// Orbit, then a param edit, then save: the saved camera is the orbited one (the edit used to
// snap the view back to the file's camera). Orbit again, let an external edit of the file hot
// reload, save: the second orbit is saved along with the external edit.
TEST(ViewerWindow, ReplayParamEditAndReloadKeepTheOrbitedCamera) {
  ASSERT_TRUE(have_xvfb()) << "xvfb-run is missing: scripts/install-deps.sh installs it";
  fs::path dir = scratch_with_mandelbulb("orbit_param");
  const auto original = saved_camera(read_text(dir / "g.json"));
  std::string log;
  int rc = -1;
  std::thread viewer([&] { rc = run_viewer(dir, replay_args("orbit_param_save.replay"), log); });
  std::string first_save;
  if (wait_for_file(dir / "saved_once.png")) first_save = read_text(dir / "g.json");
  if (wait_for_file(dir / "orbited_again.png")) {
    std::string text = read_text(dir / "g.json");
    const std::string from = "\"iterations\": 10";
    if (auto at = text.find(from); at != std::string::npos) text.replace(at, from.size(), "\"iterations\": 9");
    std::ofstream(dir / "g.json", std::ios::trunc) << text;
  }
  std::ofstream(dir / "go_reload") << "";
  viewer.join();
  ASSERT_EQ(rc, 0) << log;
  ASSERT_FALSE(first_save.empty()) << log;
  EXPECT_EQ(first_save.find("\"power\": 8"), std::string::npos) << "the slider click changed the power:\n"
                                                                << first_save;
  const auto once = saved_camera(first_save);
  EXPECT_GT(distance(once, original), 0.2) << "the saved camera is the orbited one, not the file's:\n" << first_save;
  const std::array<double, 3> origin{0, 0, 0};
  EXPECT_NEAR(distance(once, origin), distance(original, origin), 0.05) << "an orbit keeps the distance to the target";
  EXPECT_NE(log.find("reloaded"), std::string::npos) << log;
  const std::string second_save = read_text(dir / "g.json");
  EXPECT_NE(second_save.find("\"iterations\": 9"), std::string::npos) << "the external edit was reloaded:\n"
                                                                      << second_save;
  EXPECT_GT(distance(saved_camera(second_save), once), 0.2) << "the reload kept the second orbit:\n" << second_save;
  fs::remove_all(dir);
}

// Bad clipboard content through Ctrl+V: each is a status message, the viewer keeps running and
// the graph (embedded in the window screenshot) is unchanged; so does an exception thrown
// mid-frame inside a panel; a good paste afterwards works.
TEST(ViewerWindow, ReplayBadPasteLeavesTheGraphAndTheViewer) {
  ASSERT_TRUE(have_xvfb()) << "xvfb-run is missing: scripts/install-deps.sh installs it";
  fs::path dir = scratch_with_mandelbulb("bad_paste");
  const std::vector<std::string> bad = {
      R"({"nodes":[1]})",
      R"({"nodes":[{"id":"s","type":"sphere","position":["left",0]}]})",
      R"({"nodes":[{"id":"s","type":"sphere","params":{"radius":1e300}}]})",
      R"({"nodes":[{"id":"s","type":"sphere","params":{"nope":1}}]})",
      "{\"nodes\":[{\"id\":\"s\",\"type\":\"sphere\",\"params\":{\"radius\":" + std::string(5000, '[') +
          std::string(5000, ']') + "}}]}",
  };
  std::ofstream replay(dir / "paste.replay");
  replay << "wait 3\nmove 600 480\ndown left\nup left\n";
  for (const auto& clip : bad) replay << "clipboard " << clip << "\nkey v ctrl\nwait 2\n";
  // An exception mid-frame, inside the Nodes panel; then a click gives the canvas the focus again.
  replay << "throw injected by the test\nwait 2\nmove 600 480\ndown left\nup left\n";
  replay << "screenshot after_bad.png\n"
         << "clipboard {\"nodes\":[{\"id\":\"ball\",\"type\":\"sphere\",\"params\":{\"radius\":0.5}}]}\n"
         << "key v ctrl\nwait 2\nkey s ctrl\nwait 3\n";
  replay.close();
  std::string log;
  int rc = run_viewer(dir, "g.json --size 960x540 --samples 2 --replay paste.replay", log);
  ASSERT_EQ(rc, 0) << log;
  EXPECT_NE(log.find("/nodes/0: a node must be an object"), std::string::npos) << log;
  EXPECT_NE(log.find("/position"), std::string::npos) << log;
  EXPECT_NE(log.find("radius"), std::string::npos) << log;
  EXPECT_NE(log.find("unknown param 'nope'"), std::string::npos) << log;
  EXPECT_NE(log.find("nested more than"), std::string::npos) << log;
  EXPECT_NE(log.find("internal error (kept the last good state): injected by the test"), std::string::npos) << log;
  auto embedded = fx::read_embedded_graph(dir / "after_bad.png");
  ASSERT_TRUE(embedded.has_value());
  EXPECT_EQ(nlohmann::json::parse(*embedded)["nodes"].size(), 5u) << "no bad paste changed the graph:\n" << *embedded;
  const std::string saved = read_text(dir / "g.json");
  EXPECT_NE(saved.find("\"id\": \"ball\""), std::string::npos) << "the good paste went in:\n" << saved;
  EXPECT_EQ(nlohmann::json::parse(saved)["nodes"].size(), 6u) << saved;
  fs::remove_all(dir);
}

// Autosave and recovery: edit, wait for the recovery file (a fast autosave for the test), kill
// the viewer with SIGKILL, start again: the prompt offers the changes, Enter recovers, Ctrl+S
// saves them to the graph file, and the recovery file is gone.
TEST(ViewerWindow, ReplayRecoversAnEditAfterSigkill) {
  ASSERT_TRUE(have_xvfb()) << "xvfb-run is missing: scripts/install-deps.sh installs it";
  fs::path dir = scratch_with_mandelbulb("recover");
  const fs::path recovery_dir = xdg_home(dir) / "state" / "fxplorer" / "recovery";
  std::string log;
  int rc = 0;
  std::thread first([&] { rc = run_viewer(dir, replay_args("edit_and_hang.replay", "--autosave-seconds 0.5"), log); });
  long pid = 0;
  for (int i = 0; i < 1800 && pid == 0; ++i) {
    std::error_code ec;
    for (auto it = fs::directory_iterator(recovery_dir, ec); !ec && it != fs::directory_iterator(); it.increment(ec)) {
      // Only the finished file: a kill while the writer's temporary (.recovery-N.json.tmp…) is
      // not yet renamed leaves nothing to recover, which is right but not what this test checks.
      const std::string name = it->path().filename().string();
      if (name.rfind("recovery-", 0) != 0 || it->path().extension() != ".json") continue;
      const std::string text = read_text(it->path());
      if (text.find("sphere_fold") == std::string::npos) continue;
      try {
        pid = nlohmann::json::parse(text)["pid"].get<long>();
      } catch (const std::exception&) {  // caught mid-rename: try again
      }
    }
    if (pid == 0) std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  if (pid > 0) ::kill(static_cast<pid_t>(pid), SIGKILL);
  first.join();
  ASSERT_GT(pid, 0) << "no recovery file with the edit appeared:\n" << log;
  EXPECT_NE(rc, 0) << "the first viewer was killed";
  EXPECT_EQ(read_text(dir / "g.json").find("sphere_fold"), std::string::npos) << "the edit was never saved by the user";

  rc = run_viewer(dir, replay_args("recover_and_save.replay"), log);
  ASSERT_EQ(rc, 0) << log;
  EXPECT_NE(log.find("recovered the unsaved changes"), std::string::npos) << log;
  EXPECT_NE(read_text(dir / "g.json").find("\"type\": \"sphere_fold\""), std::string::npos)
      << "the recovered edit was saved";
  EXPECT_NE(read_text(dir / "g.json").find("\"generator\": \"fxplorer " FX_VERSION_FOR_TESTS "\""), std::string::npos)
      << "the viewer names itself in what it saves";
  std::error_code ec;
  EXPECT_TRUE(fs::is_empty(recovery_dir, ec)) << "saving and a clean exit remove the recovery files";
  fs::remove_all(dir);
}

// The problems panel (Ctrl+Shift+M) lists a reload error; a click selects the node it names. A
// node file whose metadata throws while the library reloads keeps the last good library and
// image, and the viewer goes on.
TEST(ViewerWindow, ReplayProblemsPanelSelectsTheNodeAndANodeFileErrorIsSurvived) {
  ASSERT_TRUE(have_xvfb()) << "xvfb-run is missing: scripts/install-deps.sh installs it";
  fs::path dir = scratch_with_mandelbulb("problems");
  fs::create_directories(dir / "nodes");
  std::ofstream(dir / "problems.replay")
      << "wait 3\nscreenshot before.png\nwait-file go\nsleep 1.2\nkey m ctrl shift\nwait 2\n"
         "move 150 62\ndown left\nup left\nwait 2\nscreenshot selected.png\n"
         "wait-file go_nodes\nsleep 1.2\nscreenshot after_nodes.png\n";
  std::string log;
  int rc = -1;
  std::thread viewer([&] {
    rc = run_viewer(dir, "g.json --size 960x540 --samples 2 --moving-scale 1 --nodes nodes --replay problems.replay",
                    log);
  });
  const std::string good = read_text(dir / "g.json");
  if (wait_for_file(dir / "before.png")) {
    std::string bad = good;
    bad.replace(bad.find("\"power\": 8.0"), 7, "\"powr\"");
    std::ofstream(dir / "g.json", std::ios::trunc) << bad;
  }
  std::ofstream(dir / "go") << "";
  if (wait_for_file(dir / "selected.png")) std::ofstream(dir / "nodes" / "bad.glsl") << "/* fxnode{\"inputs\":[0]}*/\n";
  std::ofstream(dir / "go_nodes") << "";
  viewer.join();
  ASSERT_EQ(rc, 0) << "the viewer survived the broken node file:\n" << log;
  EXPECT_NE(log.find("reload failed"), std::string::npos) << log;
  EXPECT_NE(log.find("selected bulb.powr"), std::string::npos)
      << "the click on the problem selected its node and param:\n"
      << log;
  EXPECT_TRUE(log.find("node library reload failed") != std::string::npos ||
              log.find("node file skipped") != std::string::npos)
      << log;
  const fx::Image a = fx::read_image(dir / "selected.png"), b = fx::read_image(dir / "after_nodes.png");
  EXPECT_LT(mean_abs_diff(a, b, 500, 40, 640, 290), 0.03) << "the last good image stays";
  fs::remove_all(dir);
}

// Holding an editing key does not repeat its command (key repeat fires on every slow frame).
TEST(ViewerWindow, ReplayHeldDuplicateKeyActsOnce) {
  ASSERT_TRUE(have_xvfb()) << "xvfb-run is missing: scripts/install-deps.sh installs it";
  fs::path dir = scratch_with_mandelbulb("held_keys");
  std::string log;
  int rc = run_viewer(dir, replay_args("held_keys.replay"), log);
  ASSERT_EQ(rc, 0) << log;
  const auto saved = nlohmann::json::parse(read_text(dir / "g.json"));
  EXPECT_EQ(saved["nodes"].size(), 6u) << "one duplicate of the bulb:\n" << saved.dump(1);
  fs::remove_all(dir);
}

// One replayed session: the viewer on g.json (a copy of `graph`) in a fresh folder, driven by
// `replay` (relative to that folder or absolute); `prepare` adds files first.
struct ReplayRun {
  fs::path dir;
  int rc = -1;
  std::string log;
};
ReplayRun replay_session(const std::string& name, const std::string& graph, const std::string& replay,
                         const std::function<void(const fs::path&)>& prepare = {}) {
  ReplayRun run;
  run.dir = scratch(name);
  fs::copy_file(graph, run.dir / "g.json");
  if (prepare) prepare(run.dir);
  // The replays click where the canvas frames the nodes without room for thumbnails.
  run.rc = run_viewer(run.dir, "g.json --size 960x540 --no-previews --replay '" + replay + "'", run.log);
  return run;
}

const std::string kConnectGraph = FX_SOURCE_DIR "/tests/viewer/connect.json";
std::string replay_file(const std::string& name) { return FX_SOURCE_DIR "/tests/viewer/" + name; }

nlohmann::json saved_graph(const fs::path& dir) {
  std::ifstream in(dir / "g.json");
  std::stringstream s;
  s << in.rdbuf();
  return nlohmann::json::parse(s.str());
}

const nlohmann::json* node_of(const nlohmann::json& graph, const std::string& key, const std::string& value) {
  for (const auto& n : graph["nodes"])
    if (n[key] == value) return &n;
  return nullptr;
}

// The radius in the viewer's "framed a radius of R" status line (F over the fractal); -1 if none.
double framed_radius(const std::string& log) {
  auto at = log.find("framed a radius of ");
  return at == std::string::npos ? -1.0 : std::atof(log.c_str() + at + 19);
}

// Home, F over the canvas and over the fractal, the overview, right-click on a link and a
// Ctrl+right-drag cut, all through the real UI (tests/viewer/canvas_navigation.replay).
TEST(ViewerWindow, ReplayCanvasNavigationDisconnectAndCut) {
  ASSERT_TRUE(have_xvfb()) << "xvfb-run is missing: scripts/install-deps.sh installs it";
  ReplayRun run = replay_session("canvas", kConnectGraph, replay_file("canvas_navigation.replay"));
  ASSERT_EQ(run.rc, 0) << run.log;
  // The unit sphere, measured through the GPU distance probe.
  EXPECT_NEAR(framed_radius(run.log), 1.0, 0.05) << run.log;
  auto shot = [&](const char* name) { return fx::read_image(run.dir / name); };
  const fx::Image fitted = shot("fitted.png"), moved = shot("moved.png"), home = shot("home.png"),
                  selected = shot("selected.png"), overview = shot("overview.png");
  const int cx0 = 4, cy0 = 320, cx1 = 640, cy1 = 505;  // the node canvas
  EXPECT_GT(mean_abs_diff(fitted, moved, cx0, cy0, cx1, cy1), 0.01) << "the wheel and the pan moved the canvas";
  EXPECT_LT(mean_abs_diff(fitted, home, cx0, cy0, cx1, cy1), 0.002) << "Home frames all nodes as on opening";
  EXPECT_GT(mean_abs_diff(home, selected, cx0, cy0, cx1, cy1), 0.01) << "F over the canvas framed the selection";
  EXPECT_LT(mean_abs_diff(home, selected, 200, 40, 640, 280), 0.03) << "F over the canvas left the camera alone";
  EXPECT_GT(mean_abs_diff(selected, overview, cx0, cy0, 560, cy1), 0.01) << "a click on the overview moved the view";
  // The saved file: the right-clicked link and the cut one are gone.
  const auto saved = saved_graph(run.dir);
  EXPECT_TRUE(saved["links"].empty()) << saved.dump(2);
  // Undo: first the cut (a one-link cut is a plain disconnect), then the connect it undid.
  const auto cut = run.log.find("undo disconnect paint -> render.color");
  EXPECT_NE(cut, std::string::npos) << run.log;
  EXPECT_NE(run.log.find("undo connect paint -> render.color", cut), std::string::npos)
      << "the cut link had been made: " << run.log;
  fs::remove_all(run.dir);
}

// The issue's F test: framing the example Mandelbulb gives a radius within 20% of its real extent
// (1.10 for the example power-8 bulb: tests/test_framing.cpp measures it by scanning the same
// estimate), and the picture shows the bulb, not a flat colour.
TEST(ViewerWindow, FramingTheMandelbulbFindsItsExtent) {
  ASSERT_TRUE(have_xvfb()) << "xvfb-run is missing: scripts/install-deps.sh installs it";
  ReplayRun run =
      replay_session("frame", FX_SOURCE_DIR "/graphs/examples/mandelbulb.json", "f.replay", [](const fs::path& dir) {
        std::ofstream(dir / "f.replay") << "wait 3\nmove 300 150\nkey f\nwait 6\nscreenshot framed.png\n";
      });
  ASSERT_EQ(run.rc, 0) << run.log;
  EXPECT_NEAR(framed_radius(run.log), 1.10, 0.2 * 1.10) << run.log;
  const fx::Image img = fx::read_image(run.dir / "framed.png");
  RegionStats view = stats(img, 60, 60, 580, 290);  // the part left of the inspector, above the canvas
  EXPECT_GT(view.stddev, 0.05) << "the framed bulb fills the free part of the window with detail";
  fs::remove_all(run.dir);
}

TEST(ViewerWindow, ReplayAddMenuFromAnInputByKeyboardPlacesTheNodeUpstream) {
  ASSERT_TRUE(have_xvfb()) << "xvfb-run is missing: scripts/install-deps.sh installs it";
  ReplayRun run = replay_session("add_from_input", kConnectGraph, replay_file("add_from_input.replay"));
  ASSERT_EQ(run.rc, 0) << run.log;
  const auto saved = saved_graph(run.dir);
  const nlohmann::json* added = node_of(saved, "type", "trap_mix");
  const nlohmann::json* render = node_of(saved, "id", "render");
  ASSERT_NE(added, nullptr) << "Down then Enter picked the second match:\n" << saved.dump(2);
  ASSERT_NE(render, nullptr);
  bool linked = false;
  for (const auto& l : saved["links"])
    linked |= l["from"] == (*added)["id"].get<std::string>() + ".out" && l["to"] == "render.color";
  EXPECT_TRUE(linked) << saved.dump(2);
  EXPECT_LT((*added)["position"][0].get<double>() + 190.0, (*render)["position"][0].get<double>())
      << "the new node sits left of the input it feeds, not where the link was dropped (right of it)";
  fs::remove_all(run.dir);
}

TEST(ViewerWindow, ReplayClickAfterTravelDoesNotMoveTheNode) {
  ASSERT_TRUE(have_xvfb()) << "xvfb-run is missing: scripts/install-deps.sh installs it";
  ReplayRun run = replay_session("click_travel", kConnectGraph, replay_file("click_after_travel.replay"));
  ASSERT_EQ(run.rc, 0) << run.log;
  EXPECT_NE(run.log.find("saved"), std::string::npos) << run.log;
  const auto saved = saved_graph(run.dir);
  const nlohmann::json* paint = node_of(saved, "id", "paint");
  ASSERT_NE(paint, nullptr) << saved.dump(2);
  EXPECT_EQ((*paint)["position"][0].get<double>(), 0.0) << saved.dump(2);
  EXPECT_EQ((*paint)["position"][1].get<double>(), 160.0) << saved.dump(2);
  fs::remove_all(run.dir);
}

TEST(ViewerWindow, ReplayTypingOnTheFrameTheAddMenuOpensIsKept) {
  ASSERT_TRUE(have_xvfb()) << "xvfb-run is missing: scripts/install-deps.sh installs it";
  ReplayRun run = replay_session("type_on_open", kConnectGraph, replay_file("type_on_menu_open.replay"));
  ASSERT_EQ(run.rc, 0) << run.log;
  const auto saved = saved_graph(run.dir);
  EXPECT_EQ(saved["nodes"].size(), 4u) << saved.dump(2);
  EXPECT_NE(node_of(saved, "type", "sphere_fold"), nullptr) << "the search kept what was typed:\n" << saved.dump(2);
  fs::remove_all(run.dir);
}

TEST(ViewerWindow, ReplayOpenBrowserEntersFoldersAndOpensOnDoubleClick) {
  ASSERT_TRUE(have_xvfb()) << "xvfb-run is missing: scripts/install-deps.sh installs it";
  ReplayRun run = replay_session("browser", kConnectGraph, replay_file("file_browser.replay"), [](const fs::path& dir) {
    fs::copy_file(kConnectGraph, dir / "other.json");
    fs::create_directories(dir / "sub");
  });
  ASSERT_EQ(run.rc, 0) << run.log;
  EXPECT_NE(run.log.find((run.dir / "sub" / "g.json").string()), std::string::npos) << "a click on sub/ entered it:\n"
                                                                                    << run.log;
  EXPECT_NE(run.log.find("opened " + (run.dir / "other.json").string()), std::string::npos)
      << "a double-click opened it:\n"
      << run.log;
  fs::remove_all(run.dir);
}

}  // namespace

// View > Node previews (on by default): left of the bulb's title, a thumbnail rendered while the
// view is still; the same-sized patch of canvas further left is the flat canvas.
TEST(ViewerWindow, ReplayStillViewShowsTheBulbsPreviewThumbnail) {
  ASSERT_TRUE(have_xvfb()) << "xvfb-run is missing: scripts/install-deps.sh installs it";
  fs::path dir = scratch("previews");
  fs::copy_file(FX_SOURCE_DIR "/graphs/examples/mandelbulb.json", dir / "g.json");
  std::string log;
  int rc = run_viewer(
      dir, "g.json --size 960x540 --samples 2 --replay '" FX_SOURCE_DIR "/tests/viewer/node_previews.replay'", log);
  ASSERT_EQ(rc, 0) << log;
  fx::Image img = fx::read_image(dir / "previews.png");
  ASSERT_EQ(img.width, kW);
  // The bulb's title bar is the canvas's only sdf-blue header; its thumbnail sits left of it.
  int hx = -1, hy = -1;
  for (int y = 320; y < 500 && hy < 0; ++y)
    for (int x = 0; x < 640; ++x)
      if (const float* p = img.pixel(x, y); p[2] > 0.55f && p[2] > p[0] + 0.3f && p[2] > p[1] + 0.15f) {
        hx = x, hy = y;
        break;
      }
  ASSERT_GE(hx, 60) << "no bulb title bar on the canvas";
  RegionStats thumbnail = stats(img, hx - 40, hy + 4, hx - 10, hy + 24);
  RegionStats canvas = stats(img, hx - 40, hy - 30, hx - 10, hy - 10);
  EXPECT_GT(thumbnail.stddev, 0.05) << "the bulb's thumbnail area is flat: no preview drawn";
  EXPECT_LT(canvas.stddev, 0.02);
  fs::remove_all(dir);
}

// The UI layer cache draws the same window as drawing the panels every frame, at each step of an
// input sequence that begins after an idle stretch (which reused the layer): a hover, a click that
// opens a menu, a key tap that opens a panel, each shown on the frame right after it.
TEST(ViewerWindow, ReplayCachedPanelsMatchPanelsDrawnEveryFrame) {
  if (!have_xvfb()) GTEST_SKIP() << "xvfb-run not installed";
  const fs::path dir = scratch("ui_layer");
  const std::string graph = "'" FX_SOURCE_DIR "/tests/viewer/connect.json'";
  const std::string replay =
      " --replay '" FX_SOURCE_DIR "/tests/viewer/ui_layer.replay' --size 640x400 --samples 1 --no-previews";
  std::string cached_log, plain_log;
  fs::create_directories(dir / "cached");
  fs::create_directories(dir / "plain");
  ASSERT_EQ(run_viewer(dir / "cached", graph + replay, cached_log), 0) << cached_log;
  ASSERT_EQ(run_viewer(dir / "plain", graph + replay + " --no-ui-cache", plain_log), 0) << plain_log;
  std::smatch m;
  ASSERT_TRUE(
      std::regex_search(cached_log, m, std::regex("ui layer: ([0-9]+) frames rasterised the panels, ([0-9]+) reused")))
      << cached_log;
  EXPECT_GT(std::stoi(m[2].str()), 10) << "an idle stretch should reuse the layer";
  EXPECT_GE(std::stoi(m[1].str()), 4) << "hover, menu, key and the first frame each redraw";
  ASSERT_TRUE(std::regex_search(cached_log, m, std::regex("([0-9]+) redrew only a changed part"))) << cached_log;
  EXPECT_GT(std::stoi(m[1].str()), 0) << "the status line's changes should redraw only its strip";
  for (const char* shot : {"idle.png", "hover.png", "menu.png", "key.png"}) {
    const fx::Image a = fx::read_image(dir / "cached" / shot), b = fx::read_image(dir / "plain" / shot);
    ASSERT_EQ(a.width, b.width);
    ASSERT_EQ(a.height, b.height);
    // The status line (its fps differs run to run) is left out.
    const int rows = a.height - 32;
    double worst = 0.0;
    long long off = 0;
    for (int y = 0; y < rows; ++y)
      for (int x = 0; x < a.width; ++x)
        for (int c = 0; c < 3; ++c) {
          const double d = std::abs(a.pixel(x, y)[c] - b.pixel(x, y)[c]);
          worst = std::max(worst, d);
          off += d > 3.0 / 255.0;
        }
    EXPECT_LT(off, a.width * rows / 1000)
        << shot << ": cached and plain panels differ (worst channel difference " << worst << ")";
  }
  // The steps did change the window: the menu and the Problems panel are on screen.
  const fx::Image idle = fx::read_image(dir / "cached" / "idle.png"),
                  menu = fx::read_image(dir / "cached" / "menu.png"), key = fx::read_image(dir / "cached" / "key.png");
  auto differs = [](const fx::Image& a, const fx::Image& b, int x0, int y0, int x1, int y1) {
    double sum = 0;
    for (int y = y0; y < y1; ++y)
      for (int x = x0; x < x1; ++x)
        for (int c = 0; c < 3; ++c) sum += std::abs(a.pixel(x, y)[c] - b.pixel(x, y)[c]);
    return sum / ((x1 - x0) * (y1 - y0) * 3);
  };
  EXPECT_GT(differs(idle, menu, 0, 22, 150, 120), 0.05) << "File menu not open on the frame after the click";
  EXPECT_GT(differs(idle, key, 10, 30, 300, 120), 0.05) << "Problems panel not open on the frame after Ctrl+Shift+M";
  fs::remove_all(dir);
}

// Plays a replay that holds at `wait-file baked_N` until the log shows the n-th swap to a baked
// program (the test writes baked_1 .. baked_<bakes>, waiting up to 2 minutes for each).
// Runs the viewer on `replay` and writes each sync file the replay waits for (wait-file) once the
// viewer's log holds its marker that many times: the worker's compiles take seconds under load.
struct LogSync {
  std::string file, marker;
  size_t count = 1;
};
int run_viewer_syncing(const fs::path& dir, const std::string& replay, const std::string& extra,
                       const std::vector<LogSync>& syncs, std::string& log) {
  int rc = -1;
  std::thread viewer([&] { rc = run_viewer(dir, replay_args(replay, extra), log); });
  auto count = [&](const std::string& marker) {
    const std::string text = read_text(dir / "stderr.txt");
    size_t n = 0;
    for (size_t at = text.find(marker); at != std::string::npos; at = text.find(marker, at + 1)) ++n;
    return n;
  };
  for (const LogSync& sync : syncs) {
    for (int i = 0; i < 1200 && count(sync.marker) < sync.count; ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    std::ofstream(dir / sync.file) << "";
  }
  viewer.join();
  return rc;
}

// The same writing baked_1 .. baked_N as each baked program swaps in, warm drag programs off (the
// tests that use it see the drag programs compiled once a drag starts).
int run_viewer_syncing_bakes(const fs::path& dir, const std::string& replay, size_t bakes, std::string& log) {
  std::vector<LogSync> syncs;
  for (size_t n = 1; n <= bakes; ++n) syncs.push_back({"baked_" + std::to_string(n), "program: baked (", n});
  return run_viewer_syncing(dir, replay, "--no-warm", syncs, log);
}

// The specialised program (issue 12, tests/viewer/bake_drag.replay): once the graph is still the
// baked program swaps in; a replayed slider drag swaps the uniform program back before its first
// edit is drawn and compiles nothing; still again, baked again (a new bake of the new values).
TEST(ViewerWindow, ReplayDragSwapsToTheUniformProgramAndStillBakesAgain) {
  ASSERT_TRUE(have_xvfb()) << "xvfb-run is missing: scripts/install-deps.sh installs it";
  fs::path dir = scratch_with_mandelbulb("bake_drag");
  std::string log;
  const int rc = run_viewer_syncing_bakes(dir, "bake_drag.replay", 2, log);
  ASSERT_EQ(rc, 0) << log;
  const size_t baked = log.find("program: baked (");
  ASSERT_NE(baked, std::string::npos) << "never baked while still:\n" << log;
  const size_t uniform = log.find("program: uniform (a param changed)", baked);
  ASSERT_NE(uniform, std::string::npos) << "the drag did not swap the uniform program back:\n" << log;
  EXPECT_NE(log.find("program: baked (", uniform), std::string::npos) << "not baked again after the drag:\n" << log;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(log, m,
                                std::regex(R"(program: (\w+); (\d+) bakes started, (\d+) swapped in, (\d+) back to )"
                                           R"(uniform, \d+ stale, (\d+) failed; (\d+) baked frames with stale )"
                                           R"(values; the renderer compiled (\d+) programs itself, caches (\d+))")))
      << log;
  EXPECT_EQ(m[1], "baked") << "the still graph ends on the baked program";
  EXPECT_GE(std::stoi(m[3]), 2);
  EXPECT_GE(std::stoi(m[4]), 1);
  EXPECT_EQ(m[5], "0") << "no bake failed";
  EXPECT_EQ(m[6], "0") << "every frame after an edit drew the uniform program";
  EXPECT_EQ(m[7], "1") << "the uniform program compiled once (at open), never during the drag";
  EXPECT_LE(std::stoi(m[8]), 8);
  // The power's 8 is a fast value: a constant of the uniform program at open. The drag's first
  // edit moved it, so the viewer took the general uniform program, which the worker had made.
  const size_t ready = log.find("general uniform program ready");
  ASSERT_NE(ready, std::string::npos) << "the worker did not make the general uniform program:\n" << log;
  const size_t general = log.find("uniform program: general (bulb.power left its fast value; from the cache)");
  ASSERT_NE(general, std::string::npos) << "the drag did not take the general uniform program:\n" << log;
  EXPECT_LT(ready, general);
  EXPECT_LT(general, uniform) << "the swap back drew the general program";
  EXPECT_NE(log.find("general uniform programs: 1 made on the worker, 1 taken from the cache, 0 compiled on the UI "
                     "thread"),
            std::string::npos)
      << log;
  EXPECT_NE(log.find("; 0 uniform frames with a moved fast constant"), std::string::npos) << log;
  fs::remove_all(dir);
}

// The drag program (issue 12, tests/viewer/drag_program.replay): during a long drag of the power
// slider the viewer swaps in a program baked but for the power (compiled on the worker, nothing on
// the UI thread), draws it with the dragged values (no frame of other values), and still again
// the baked program of the new power; a second drag of the power reuses the drag program from
// the renderer's cache (no worker); the power saved is the dragged one.
TEST(ViewerWindow, ReplayDragDrawsTheDragProgramThenTheBakedOne) {
  ASSERT_TRUE(have_xvfb()) << "xvfb-run is missing: scripts/install-deps.sh installs it";
  fs::path dir = scratch_with_mandelbulb("drag_program");
  std::string log;
  const int rc = run_viewer_syncing_bakes(dir, "drag_program.replay", 3, log);
  ASSERT_EQ(rc, 0) << log;
  const size_t baked = log.find("program: baked (");
  ASSERT_NE(baked, std::string::npos) << "never baked while still:\n" << log;
  const size_t uniform = log.find("program: uniform (a param changed)", baked);
  ASSERT_NE(uniform, std::string::npos) << "the drag did not swap the uniform program in:\n" << log;
  const size_t drag = log.find("program: drag: bulb.power (glslang ", uniform);
  ASSERT_NE(drag, std::string::npos) << "no drag program swapped in during the drag:\n" << log;
  const size_t baked_again = log.find("program: baked (", drag);
  ASSERT_NE(baked_again, std::string::npos) << "not baked after the drag:\n" << log;
  EXPECT_NE(log.find("program: drag: bulb.power (reused from the cache", baked_again), std::string::npos)
      << "the second drag of the power, the others unchanged, did not reuse its program:\n"
      << log;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(log, m,
                                std::regex(R"(program: (\w+); (\d+) bakes started, (\d+) swapped in, \d+ back to )"
                                           R"(uniform, \d+ stale, (\d+) failed; (\d+) baked frames with stale )"
                                           R"(values; the renderer compiled (\d+) programs itself, caches (\d+).*)"
                                           R"(drag programs: (\d+) started, (\d+) swapped in \((\d+) reused from the )"
                                           R"(cache, \d+ warm\), (\d+) frames drawn with one)")))
      << log;
  EXPECT_EQ(m[1], "baked") << "the still graph ends on the baked program";
  EXPECT_GE(std::stoi(m[3]), 5) << "baked, drag, baked, drag (reused), baked";
  EXPECT_EQ(m[4], "0") << "no program failed";
  EXPECT_EQ(m[5], "0") << "every frame drew a program that has the graph's values";
  EXPECT_EQ(m[6], "1") << "the uniform program compiled once (at open), never during the drag";
  EXPECT_LE(std::stoi(m[7]), 8);
  EXPECT_GE(std::stoi(m[9]), 2);
  EXPECT_GE(std::stoi(m[10]), 1) << "the second drag without the worker";
  EXPECT_GT(std::stoi(m[11]), 0) << "the drag program drew frames of the drags";
  const std::string saved = read_text(dir / "g.json");
  std::smatch p;
  ASSERT_TRUE(std::regex_search(saved, p, std::regex(R"("power": ([0-9.]+))"))) << saved;
  EXPECT_GT(std::abs(std::stod(p[1]) - 8.0), 0.2) << "the drags moved the power";
  fs::remove_all(dir);
}

// Warm drag programs (issue 12, tests/viewer/warm_drag.replay): with the bulb selected and the
// graph still, the drag programs of its sliders are made on the worker after the bake; a quick
// drag of the power then swaps the power's in at its first edit (no frame of the uniform
// program, nothing compiled on the UI thread), and still again the baked program of the new power.
TEST(ViewerWindow, ReplayDragOfASelectedNodeStartsOnItsWarmDragProgram) {
  ASSERT_TRUE(have_xvfb()) << "xvfb-run is missing: scripts/install-deps.sh installs it";
  fs::path dir = scratch_with_mandelbulb("warm_drag");
  std::string log;
  const int rc = run_viewer_syncing(
      dir, "warm_drag.replay", "",
      {{"warm_ready", "warm drag program ready: bulb.power"}, {"baked_2", "program: baked (", 2}}, log);
  ASSERT_EQ(rc, 0) << log;
  const size_t ready = log.find("warm drag program ready: bulb.power");
  ASSERT_NE(ready, std::string::npos) << "the power's drag program was never warmed:\n" << log;
  ASSERT_LT(log.find("program: baked ("), ready) << "warm programs come after the bake:\n" << log;
  const size_t first = log.find("fxplorer view: program: ", ready);
  ASSERT_NE(first, std::string::npos) << "the drag swapped nothing in:\n" << log;
  EXPECT_EQ(log.compare(first, 50, "fxplorer view: program: drag: bulb.power (warm, sw"), 0)
      << "the drag's first edit did not take the warm program:\n"
      << log.substr(first, 200);
  const size_t baked_again = log.find("program: baked (", first);
  ASSERT_NE(baked_again, std::string::npos) << "not baked after the drag:\n" << log;
  EXPECT_EQ(log.substr(first, baked_again - first).find("program: uniform"), std::string::npos)
      << "a frame of the drag drew the uniform program:\n"
      << log.substr(first, baked_again - first);
  std::smatch m;
  ASSERT_TRUE(std::regex_search(
      log, m,
      std::regex(R"((\d+) failed; (\d+) baked frames with stale values; the renderer compiled (\d+) programs itself.*)"
                 R"(\((\d+) reused from the cache, (\d+) warm\), (\d+) frames drawn with one; warm drag programs: )"
                 R"((\d+) started, (\d+) kept)")))
      << log;
  EXPECT_EQ(m[1], "0") << "no program failed";
  EXPECT_EQ(m[2], "0") << "every frame drew a program that has the graph's values";
  EXPECT_EQ(m[3], "1") << "the uniform program compiled once (at open): the warm one came from the cache";
  EXPECT_GE(std::stoi(m[5]), 1) << "the drag took a warm program";
  EXPECT_GT(std::stoi(m[6]), 0) << "the drag program drew the drag's frames";
  EXPECT_GE(std::stoi(m[8]), 1);
  EXPECT_LE(std::stoi(m[7]), static_cast<int>(2 * fx::editor::kMaxWarmPrograms)) << "the bulb's sliders, twice at most";
  const std::string saved = read_text(dir / "g.json");
  std::smatch p;
  ASSERT_TRUE(std::regex_search(saved, p, std::regex(R"("power": ([0-9.]+))"))) << saved;
  EXPECT_GT(std::abs(std::stod(p[1]) - 8.0), 0.2) << "the drag moved the power";
  fs::remove_all(dir);
}

// An undo back to baked values (issue 12, tests/viewer/undo_cached_bake.replay): the baked
// program of the values before a drag is still in the renderer's cache, so the undo draws it at
// once, before the power's warm drag program and the uniform one: nothing waits for the graph to
// be still, no bake is made again.
TEST(ViewerWindow, ReplayUndoBackToBakedValuesDrawsTheirBakedProgramAtOnce) {
  ASSERT_TRUE(have_xvfb()) << "xvfb-run is missing: scripts/install-deps.sh installs it";
  fs::path dir = scratch_with_mandelbulb("undo_cached_bake");
  std::string log;
  const int rc = run_viewer_syncing(dir, "undo_cached_bake.replay", "",
                                    {{"baked_1", "program: baked (", 1},
                                     {"baked_2", "program: baked (", 2},
                                     {"cached", "program: baked (from the cache at an edit"}},
                                    log);
  ASSERT_EQ(rc, 0) << log;
  const size_t cached = log.find("program: baked (from the cache at an edit");
  ASSERT_NE(cached, std::string::npos) << "the undo did not find the baked program of its values:\n" << log;
  ASSERT_LT(log.rfind("program: baked (", cached - 1), cached) << log;
  EXPECT_EQ(log.find("program: baked (", cached + 1), std::string::npos)
      << "baked again after the undo: the cached program was not taken as the bake\n"
      << log.substr(cached);
  std::smatch m;
  ASSERT_TRUE(std::regex_search(
      log, m,
      std::regex(R"(program: (\w+); (\d+) bakes started.* (\d+) baked frames with stale values; the renderer )"
                 R"(compiled (\d+) programs itself.*baked programs taken from the cache at an edit: (\d+))")))
      << log;
  EXPECT_EQ(m[1], "baked") << "the graph ends on the baked program";
  EXPECT_EQ(m[3], "0") << "every frame drew a program that has the graph's values";
  EXPECT_EQ(m[4], "1") << "the uniform program compiled once (at open)";
  EXPECT_EQ(m[5], "1");
  const std::string saved = read_text(dir / "g.json");
  std::smatch p;
  ASSERT_TRUE(std::regex_search(saved, p, std::regex(R"("power": ([0-9.]+))"))) << saved;
  EXPECT_NEAR(std::stod(p[1]), 8.0, 1e-9) << "the undo put the power back";
  fs::remove_all(dir);
}

// Warm enum programs (tests/viewer/warm_enum.replay): with the bulb selected and the graph still,
// the uniform programs of its trap combo's other options are made on the worker; picking "point"
// with quick clicks then rebuilds from the renderer's cache, compiling nothing on the UI thread.
TEST(ViewerWindow, ReplayComboChoiceOfASelectedNodeFindsItsWarmProgram) {
  ASSERT_TRUE(have_xvfb()) << "xvfb-run is missing: scripts/install-deps.sh installs it";
  fs::path dir = scratch_with_mandelbulb("warm_enum");
  std::string log;
  const int rc = run_viewer_syncing(
      dir, "warm_enum.replay", "",
      {{"warm_ready", "warm enum program ready: bulb.trap = point"}, {"baked_2", "program: baked (", 2}}, log);
  ASSERT_EQ(rc, 0) << log;
  const size_t ready = log.find("warm enum program ready: bulb.trap = point");
  ASSERT_NE(ready, std::string::npos) << "the combo's program was never warmed:\n" << log;
  EXPECT_LT(log.find("program: baked ("), ready) << "warm programs come after the bake:\n" << log;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(
      log, m, std::regex(R"(the renderer compiled (\d+) programs itself.*warm enum programs: (\d+) kept)")))
      << log;
  EXPECT_EQ(m[1], "1") << "the uniform program of open; the combo's came from the cache:\n" << log;
  EXPECT_GE(std::stoi(m[2]), 1);
  ASSERT_TRUE(std::regex_search(log, m, std::regex(R"((\d+) shader builds)"))) << log;
  EXPECT_EQ(m[1], "2") << "open and the combo choice";
  EXPECT_NE(read_text(dir / "g.json").find(R"("trap": "point")"), std::string::npos) << read_text(dir / "g.json");
  fs::remove_all(dir);
}

// The timeline through the real UI, with quick clicks as on slow hardware
// (tests/viewer/timeline_keys.replay): View > Timeline, select the bulb, key its power at 0 s with
// the inspector's key button, click the bar at ~2 s, click the power slider (an animated param:
// the edit keys it there), key it again with the button, key it at 1 s and Delete that key on
// the bar, drag the 2 s key to 3 s, Key camera (at 1 s), Loop on, play for a moment, pause, save. The saved file holds
// the tracks, and nothing recompiled while playing.
TEST(ViewerWindow, ReplayTimelineKeysPlayAndSave) {
  ASSERT_TRUE(have_xvfb()) << "xvfb-run is missing: scripts/install-deps.sh installs it";
  ReplayRun run;
  run.dir = scratch_with_mandelbulb("timeline");
  // Two samples: once they are in, frames stop drawing, so the replay stays quick under load.
  run.rc = run_viewer(run.dir, replay_args("timeline_keys.replay", "--no-previews"), run.log);
  ASSERT_EQ(run.rc, 0) << run.log;
  const nlohmann::json g = saved_graph(run.dir);
  ASSERT_TRUE(g.contains("animation")) << "no animation saved:\n" << g.dump(1) << run.log;
  const auto& tracks = g["animation"]["tracks"];
  auto track = [&](const std::string& name) -> nlohmann::json {
    for (const auto& t : tracks)
      if (t["param"] == name) return t["keys"];
    return nlohmann::json::array();
  };
  const nlohmann::json power = track("bulb.power");
  ASSERT_EQ(power.size(), 2u) << g["animation"].dump(1) << run.log;
  EXPECT_EQ(power[0]["time"].get<double>(), 0.0);
  EXPECT_EQ(power[0]["value"].get<double>(), 8.0) << "the first key holds the power the file had";
  EXPECT_NEAR(power[1]["time"].get<double>(), 3.0, 0.3) << "the key clicked in at 2 s was dragged to 3 s";
  EXPECT_GT(std::abs(power[1]["value"].get<double>() - 8.0), 0.5) << "the slider click changed the keyed value";
  EXPECT_EQ(g["nodes"][0]["params"]["power"].get<double>(), 8.0) << "keying leaves the static value";
  for (const char* p : {"render.camera_position", "render.camera_target", "render.fov"}) {
    const nlohmann::json keys = track(p);
    ASSERT_EQ(keys.size(), 1u) << p << ": " << g["animation"].dump(1);
    EXPECT_NEAR(keys[0]["time"].get<double>(), 1.0, 0.3) << p << ": keyed where the bar was clicked last";
  }
  std::smatch m;
  ASSERT_TRUE(std::regex_search(
      run.log, m, std::regex("timeline: ([0-9]+) frames played; ([0-9]+) shader builds, ([0-9]+) while playing")))
      << run.log;
  EXPECT_GE(std::stoi(m[1].str()), 5) << "Space did not play:\n" << run.log;
  EXPECT_EQ(std::stoi(m[3].str()), 0) << "playing recompiled the shader:\n" << run.log;
  EXPECT_EQ(std::stoi(m[2].str()), 1) << "a key edit recompiled the shader:\n" << run.log;
  EXPECT_TRUE(g["animation"]["loop"].get<bool>()) << "the Loop checkbox";
  EXPECT_NE(run.log.find("undo delete key bulb.power at 1 s"), std::string::npos) << "Delete on the bar:\n" << run.log;
  EXPECT_NE(run.log.find("redo delete key bulb.power at 1 s"), std::string::npos) << run.log;
  EXPECT_NE(run.log.find("undo move key bulb.power from 2 s"), std::string::npos) << "a key drag is one step:\n"
                                                                                  << run.log;
  EXPECT_EQ(run.log.find("undo move key", run.log.find("undo move key") + 1), std::string::npos) << run.log;
  EXPECT_NE(run.log.find("saved"), std::string::npos) << run.log;
  fs::remove_all(run.dir);
  fs::remove_all(xdg_home(run.dir));
}

namespace {

// The code node through the real UI (tests/viewer/code_node.replay): added from the add menu
// linked into render.color, its body typed right after clicking into the editor, a typo's
// glslang error reported at its body line and gone once fixed, saved; the saved body draws red.
TEST(ViewerWindow, ReplayCodeNodeTypedCheckedFixedAndSaved) {
  ASSERT_TRUE(have_xvfb()) << "xvfb-run is missing: scripts/install-deps.sh installs it";
  ReplayRun run = replay_session("code_node", kConnectGraph, replay_file("code_node.replay"));
  ASSERT_EQ(run.rc, 0) << run.log;
  const size_t typo = run.log.find("fxplorer view: code 'code' body line 1: ");
  ASSERT_NE(typo, std::string::npos) << "the typo's error, at its body line:\n" << run.log;
  EXPECT_NE(run.log.find("fxplorer view: code 'code' compiles", typo), std::string::npos)
      << "the error goes away once fixed:\n"
      << run.log;
  const auto saved = saved_graph(run.dir);
  const nlohmann::json* code = node_of(saved, "type", "code");
  ASSERT_NE(code, nullptr) << saved.dump(2);
  EXPECT_EQ(saved["version"], 4);
  EXPECT_EQ((*code)["code"]["output"], "color");
  EXPECT_EQ((*code)["code"]["body"], "return vec3(1.0, 0.1, 0.1) * $amount;") << saved.dump(2);
  bool linked = false;
  for (const auto& l : saved["links"])
    linked |= l["from"] == (*code)["id"].get<std::string>() + ".out" && l["to"] == "render.color";
  EXPECT_TRUE(linked) << saved.dump(2);
  // The gutter left of the code field numbers the lines: with the typo, line 1's number is red;
  // fixed, it is grey (no red there at all).
  const auto red_in_gutter = [](const fx::Image& img) {
    int red = 0;
    for (int y = 190; y < 212; ++y)
      for (int x = 660; x < 684; ++x) {
        const float* p = img.pixel(x, y);
        red += p[0] > 0.5f && p[1] < 0.7f * p[0] && p[2] < 0.7f * p[0];
      }
    return red;
  };
  EXPECT_GT(red_in_gutter(fx::read_image((run.dir / "typo.png").string())), 6) << "line 1's number in red";
  EXPECT_EQ(red_in_gutter(fx::read_image((run.dir / "fixed.png").string())), 0) << "no error line once fixed";
  // The sphere's middle in the window: red, not the default grey.
  const fx::Image fixed = fx::read_image((run.dir / "fixed.png").string());
  RegionStats red = stats(fixed, kSphereMiddle[0], kSphereMiddle[1], kSphereMiddle[2], kSphereMiddle[3]);
  EXPECT_GT(red.mean[0], 2.0 * red.mean[1]) << red.mean[0] << " " << red.mean[1];
  fs::remove_all(run.dir);
}

}  // namespace
