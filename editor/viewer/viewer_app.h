// SPDX-License-Identifier: MIT
#pragma once
// `fxplorer view`: the GLFW window with the fractal filling it and the editor panels over it.
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "fx/node_library.h"

namespace fx::viewer {

struct ViewerOptions {
  std::filesystem::path graph_file;
  // graph_file does not exist yet: the window opens the new-graph template with that path, so
  // Ctrl+S creates it (`fxplorer view new.json`).
  bool create_graph_file = false;
  std::string generator;  // written into every graph the viewer saves ("fxplorer 0.1.0")
  int width = 1280, height = 720;
  int max_samples = 64;       // accumulation cap when still
  double moving_scale = 0.0;  // resolution scale while moving; 0 = adapt to ~30 fps
  // Test-only: run N frames (0 = until closed), write a screenshot of the window at the end,
  // feed input from a replay file, turn the camera every frame (frame-rate measurement).
  int frames = 0;
  std::filesystem::path screenshot;
  std::filesystem::path replay;
  bool orbit_demo = false;
  bool until_still = false;  // exit once still with every sample and no F12 job (frames caps it)
  int shot_width = 1920, shot_height = 1080, shot_samples = 16;  // what the F12 dialog starts with
  // Unsaved changes go to a recovery file (editor/model/recovery.h) this long after the last
  // edit, and every 1.5 times as long during a run of edits (editor/model/autosave_schedule.h).
  double autosave_seconds = 1.0;
  // Testing: every frame takes at least this long (a slow machine, for the input queue's tests).
  int min_frame_ms = 0;
  bool node_previews = true;                  // View > Node previews at start
  bool ui_cache = true;                       // panels rasterised only when they change (viewer/ui_layer.h)
  bool bake = true;                           // a baked program once the graph is still (viewer/program_specialiser.h)
  bool warm = true;                           // the selected node's drag programs made while still (the same)
  std::function<NodeLibrary()> load_library;  // built-in + user folders
  // Hot-reloaded node folders: the source tree's nodes/ of a development build (on a change it
  // replaces the built-in library, prelude included) and the user's --nodes folders.
  std::filesystem::path source_node_dir;
  std::vector<std::filesystem::path> user_node_dirs;
};

// Returns the process exit code. Throws std::runtime_error when no window/context can be made.
int run_viewer(const ViewerOptions& options);

}  // namespace fx::viewer
