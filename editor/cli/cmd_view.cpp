// SPDX-License-Identifier: MIT
// fxplorer view: the window with the node editor (editor/viewer/).
#include <filesystem>
#include <iostream>
#include <regex>

#include <unistd.h>

#include "commands.h"
#include "model/library_index.h"
#include "viewer/viewer_app.h"

namespace fx::cli {

namespace {
namespace fs = std::filesystem;

struct ViewCliOptions {
  std::string file;
  std::string size = "1280x720";
  int frames = 0;
  std::string screenshot;
  std::string replay;
  int samples = 64;
  double moving_scale = 0.0;
  bool no_previews = false;
  bool no_ui_cache = false;
  bool no_bake = false;
  bool no_warm = false;
  bool orbit_demo = false;
  std::string shot_size = "1920x1080";
  int shot_samples = 16;
  bool until_still = false;
  double autosave_seconds = 1.0;
  int frame_ms = 0;
};

std::pair<int, int> parse_window_size(const std::string& option, const std::string& text) {
  std::smatch m;
  if (!std::regex_match(text, m, std::regex(R"((\d{1,5})x(\d{1,5}))")))
    throw InputError(
        {{"", 0, 0, "", "", option + " must be WxH, e.g. 1280x720 (got '" + text + "')", DiagnosticKind::Option}});
  return {std::stoi(m[1]), std::stoi(m[2])};
}

fs::path executable_dir() {
  std::error_code ec;
  fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path{} : exe.parent_path();
}

// The source tree of a development build (build/<preset>/editor/fxplorer), or of the cwd.
std::vector<fs::path> source_roots() {
  std::vector<fs::path> roots{fs::current_path()};
  fs::path dir = executable_dir();
  for (int up = 0; up < 4 && !dir.empty(); ++up, dir = dir.parent_path()) roots.push_back(dir);
  return roots;
}

fs::path find_in_source(const fs::path& relative) {
  for (const auto& root : source_roots())
    if (std::error_code ec; fs::exists(root / relative, ec)) return root / relative;
  return {};
}
}  // namespace

void register_view(CLI::App& app, const GlobalOptions& global, CommandBody& run) {
  auto o = std::make_shared<ViewCliOptions>();
  CLI::App* cmd = app.add_subcommand("view", kViewAbout);
  cmd->add_option("graph", o->file, "Graph file (default: graphs/examples/mandelbulb.json)")->type_name("GRAPH.json");
  cmd->add_option("--size", o->size, "Window size")->type_name("WxH");
  cmd->add_option("--samples", o->samples, "Samples accumulated when the view is still")->check(CLI::Range(1, 4096));
  cmd->add_option("--moving-scale", o->moving_scale, "Resolution scale while moving (default: adapt to ~30 fps)")
      ->check(CLI::Range(0.0, 1.0));
  auto* test = "Testing";
  cmd->add_option("--frames", o->frames, "Run this many frames, then exit")->group(test);
  cmd->add_option("--screenshot", o->screenshot, "Write a screenshot of the window after the last frame")
      ->group(test)
      ->type_name("OUT.png");
  cmd->add_option("--replay", o->replay, "Feed mouse/key events from a replay file (docs/viewer.md)")
      ->group(test)
      ->type_name("FILE");
  cmd->add_flag("--orbit-demo", o->orbit_demo, "Turn the camera every frame (frame-rate measurement)")->group(test);
  cmd->add_option("--shot-size", o->shot_size, "Size the F12 screenshot dialog starts with")
      ->type_name("WxH")
      ->capture_default_str();
  cmd->add_option("--shot-samples", o->shot_samples, "Samples the F12 screenshot dialog starts with")
      ->check(CLI::Range(1, 65536))
      ->capture_default_str();
  cmd->add_flag("--until-still", o->until_still,
                "Exit once the still picture has all its samples and no screenshot renders (--frames caps it)")
      ->group(test);
  cmd->add_flag("--no-previews", o->no_previews, "Start with View > Node previews off (no thumbnails on the canvas)");
  cmd->add_flag("--no-ui-cache", o->no_ui_cache,
                "Rasterise the panels every frame, even when unchanged (for comparison)");
  cmd->add_flag("--no-bake", o->no_bake, "Keep the uniform program when still: no baked program (for comparison)");
  cmd->add_flag("--no-warm", o->no_warm,
                "Make drag programs only once a drag starts, not for the selected node's sliders while still");
  cmd->add_option("--autosave-seconds", o->autosave_seconds,
                  "Seconds after the last edit before unsaved changes go to the recovery file (default 1; "
                  "during a run of edits every 1.5 times as long)")
      ->group(test)
      ->check(CLI::Range(0.1, 3600.0));
  cmd->add_option("--frame-ms", o->frame_ms, "Make every frame take at least this long (a slow machine)")
      ->group(test)
      ->check(CLI::Range(0, 10000));
  cmd->callback([&run, &global, o] {
    run = [&global, o] {
      viewer::ViewerOptions v;
      const auto [width, height] = parse_window_size("--size", o->size);
      v.width = std::max(64, width);
      v.height = std::max(64, height);
      const auto [shot_width, shot_height] = parse_window_size("--shot-size", o->shot_size);
      if (shot_width < 1 || shot_height < 1)
        throw InputError({{"", 0, 0, "", "", "--shot-size must be at least 1x1", DiagnosticKind::Option}});
      v.shot_width = shot_width;
      v.shot_height = shot_height;
      v.shot_samples = o->shot_samples;
      v.until_still = o->until_still;
      v.graph_file = o->file;
      v.generator = program_version();
      // A graph file that does not exist yet is a new graph to create there (if its folder can
      // take it: a missing or read-only folder is refused now, as every writing command does).
      if (std::error_code ec;
          !v.graph_file.empty() && !fs::exists(v.graph_file, ec) && !ec && v.graph_file.extension() == ".json") {
        check_output_writable(v.graph_file.string());
        v.create_graph_file = true;
      }
      if (v.graph_file.empty()) {
        v.graph_file = find_in_source("graphs/examples/mandelbulb.json");
        if (const fs::path shipped = editor::find_examples_dir(executable_dir());
            v.graph_file.empty() && !shipped.empty())
          v.graph_file = shipped / "examples" / "mandelbulb.json";
        if (v.graph_file.empty())
          throw InputError(
              {{"", 0, 0, "", "", "no graph given and graphs/examples/mandelbulb.json not found; pass a graph file",
                DiagnosticKind::Io}});
      }
      v.max_samples = o->samples;
      v.moving_scale = o->moving_scale;
      v.frames = o->frames;
      v.screenshot = o->screenshot;
      v.replay = o->replay;
      v.orbit_demo = o->orbit_demo;
      v.autosave_seconds = o->autosave_seconds;
      v.min_frame_ms = o->frame_ms;
      v.node_previews = !o->no_previews;
      v.ui_cache = !o->no_ui_cache;
      v.bake = !o->no_bake;
      v.warm = !o->no_warm;
      v.load_library = [&global] { return load_node_library(global); };
      // A development build watches its source nodes/ folder, so editing a node file hot-reloads.
      if (fs::path nodes = find_in_source("nodes/core/prelude.glsl"); !nodes.empty())
        v.source_node_dir = nodes.parent_path().parent_path();
      for (const auto& d : global.node_dirs) v.user_node_dirs.push_back(d);
      return viewer::run_viewer(v);
    };
  });
}

}  // namespace fx::cli
