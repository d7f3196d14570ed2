// SPDX-License-Identifier: MIT
#pragma once
// The viewer's state and its jobs, one file each (private to editor/viewer):
//   viewer_app.cpp       run_viewer and the frame loop (events, UI, camera, render, present)
//   viewer_window.*      GLFW window, GL context, ImGui context and backends, dropped files
//   viewer_document.cpp  the document: open, save, rebuild the shader, params, camera, undo/redo
//   viewer_files.cpp     recent files, file watching and hot reload, autosave and recovery
//   viewer_camera.cpp    mouse and keys on the fractal, F (frame the fractal)
//   viewer_input.cpp     the input queue's frame into ImGui, keys routed to the panel under the mouse
//   viewer_render.cpp    the progressive picture each frame, F12 jobs, window screenshots, export
//   viewer_menus.cpp     the main menu, path popups, the unsaved-changes and recovery prompts
//   viewer_panels.cpp    layout and the panels drawn each frame, status line, global shortcuts
//   viewer_timeline.cpp  the timeline's window, playback (animated uniforms per frame), Key camera
//   replay_driver.*      replayed input for tests
//   ui_layer.*           the panels' pixels, kept while they do not change
//   progressive_view.*   the accumulation shown behind the panels (its schedule has no GL:
//                        editor/model/progressive_schedule.h)
#include <imgui.h>

#include <array>
#include <chrono>
#include <filesystem>
#include <future>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "frame_sequence.h"
#include "fx/codegen.h"
#include "fx/distance_probe.h"
#include "fx/renderer.h"
#include "model/autosaver.h"
#include "model/camera.h"
#include "model/editor_document.h"
#include "model/framing.h"
#include "model/input_queue.h"
#include "model/key_routing.h"
#include "model/progressive_schedule.h"
#include "model/recovery.h"
#include "viewer/code_editor.h"
#include "viewer/file_browser.h"
#include "viewer/fonts.h"
#include "viewer/library_panel.h"
#include "viewer/node_canvas.h"
#include "viewer/node_previews.h"
#include "viewer/problems_panel.h"
#include "viewer/program_specialiser.h"
#include "viewer/progressive_view.h"
#include "viewer/replay_driver.h"
#include "viewer/timeline_panel.h"
#include "viewer/ui_layer.h"
#include "viewer/viewer_app.h"

struct GLFWwindow;

namespace fx::viewer {

namespace fs = std::filesystem;
using editor::Change;
using Clock = std::chrono::steady_clock;

inline double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }
// The file's modification time; none when it cannot be read (viewer_files.cpp).
std::optional<fs::file_time_type> mtime(const fs::path& p);
// The user's fxplorer config folder ($XDG_CONFIG_HOME/fxplorer or ~/.config/fxplorer).
fs::path config_dir();
// The shipped example graphs' folder (library_index.h's find_examples_dir from the executable;
// viewer_library.cpp), found once.
const fs::path& examples_dir();
// A fingerprint of every node file in the watched folders (paths + mtimes).
std::string node_dirs_stamp(const std::vector<fs::path>& dirs);

class Viewer {
 public:
  explicit Viewer(const ViewerOptions& options) : options_(options) {}
  int run();

 private:
  const ViewerOptions& options_;
  GLFWwindow* window_ = nullptr;
  NodeLibrary library_;
  std::unique_ptr<editor::EditorDocument> doc_;
  std::unique_ptr<Renderer> renderer_;
  std::unique_ptr<ProgramSpecialiser> specialiser_;  // the baked program once the graph is still
  std::unique_ptr<DistanceProbe> probe_;
  CodeEditor code_editor_;  // the inspector's editor of a selected code node
  NodeCanvas canvas_;
  CanvasFonts fonts_;
  FileBrowser browser_;
  bool browser_took_ = false;  // a double-click in the browser confirms the popup
  editor::Camera camera_;
  GeneratedShader shader_;  // the last good one (what is on screen)
  bool has_shader_ = false;
  ProblemList problems_;
  std::map<std::string, std::string> node_errors_;  // problems_.by_node(), for the canvas
  std::string status_;
  bool status_is_error_ = false;
  Clock::time_point status_time_ = Clock::now();
  std::string title_;
  fs::path template_source_;  // the shipped graph the untitled document was opened from

  // The live camera goes into the document when a gesture ends (commit_camera).
  bool camera_gesture_ = false;
  Clock::time_point last_camera_commit_{};
  std::optional<editor::SetCamera> file_camera_;  // the camera the graph file holds

  // What waits on the unsaved-changes prompt, and whether a Save As goes on with it.
  enum class Pending { None, Close, Open, New };
  Pending pending_ = Pending::None;
  fs::path pending_path_;
  bool want_unsaved_prompt_ = false, continue_after_save_as_ = false;

  // Autosave and recovery.
  std::unique_ptr<editor::Autosaver> autosaver_;  // this process's recovery file, written on its thread
  std::optional<editor::Recovery> offered_recovery_;
  bool want_recovery_prompt_ = false;
  std::string injected_throw_;  // replay `throw`: tests the exception boundary
  ReplayDriver replay_;

  // input (viewer_input.cpp): this frame's events and where its keys go
  editor::InputFrame input_frame_;
  editor::KeyTarget key_target_ = editor::KeyTarget::Picture;
  editor::KeyOwners key_owners_;

  // progressive display
  std::unique_ptr<ProgressiveView> progressive_;
  std::unique_ptr<NodePreviews> previews_;
  std::unique_ptr<UiLayer> ui_layer_;  // thumbnails on the canvas, rendered when idle
  bool show_previews_ = options_.node_previews;
  bool restart_ = true;
  double last_frame_seconds_ = 0.0;  // the whole previous frame: events, UI, render, present

  // F12: a render job stepped a frame budget at a time
  struct ScreenshotJob {
    std::unique_ptr<RenderJob> job;
    fs::path path;
    std::string graph_json;
    Clock::time_point started;
    long long frames = 0;  // UI frames drawn while it rendered
    long long turns = 0;   // frames it was offered: it takes two in three
  };
  std::unique_ptr<ScreenshotJob> shot_;
  std::future<void> shot_write_;    // the finished picture being written, off the UI thread
  std::string shot_write_message_;  // the status once it is written
  long long shot_frames_total_ = 0;
  editor::PresentedFrames presented_;

  // files
  std::optional<fs::file_time_type> graph_mtime_;
  std::string node_stamp_;
  std::vector<fs::path> watched_dirs_;
  Clock::time_point last_poll_ = Clock::now();
  std::vector<std::string> recent_;

  // timeline (timeline_panel.*): the time the picture shows; animated params are uniforms set
  // from their tracks each time it changes (cli::AnimatedUniforms, as `render --frames` does)
  bool show_timeline_ = false;  // shown when a graph with an animation opens
  TimelinePanel timeline_;
  // The tracks as segment tables, built again only when the graph (its revision) or the shader
  // changes, not on every frame that plays.
  std::unique_ptr<cli::AnimatedUniforms> animated_;
  long animated_revision_ = -1;
  std::uint64_t animated_shader_hash_ = 0;
  long long shader_builds_ = 0, shader_builds_playing_ = 0, frames_played_ = 0;  // test mode reports them
  long long stale_fast_frames_ = 0;  // frames of the uniform program with a moved fast constant (0)

  // panels
  bool show_nodes_ = true, show_inspector_ = true, show_status_ = true, show_problems_ = false;
  bool show_library_ = false, library_appearing_ = false;  // View > Library (viewer_library.cpp)
  bool show_shortcuts_ = false;                            // Help > Keyboard shortcuts (F1)
  std::unique_ptr<LibraryPanel> library_panel_;
  // x0 y0 x1 y1 of the edge panels drawn this frame (Nodes, Inspector, Timeline, status line): the
  // render's frame is the part of the window they leave (visible_viewport()).
  std::vector<std::array<float, 4>> panel_rects_;
  ImageFrame picture_frame_;  // where the progressive picture's frame lies now
  ImVec2 last_display_{0, 0};
  bool want_open_ = false, want_save_as_ = false, want_shot_ = false, want_export_ = false;
  char path_buf_[512] = "";
  int shot_size_[2] = {1920, 1080};
  int shot_samples_ = 16;
  int export_target_ = 0;
  bool export_bake_ = true;

  // fps
  int frames_ = 0;
  Clock::time_point fps_start_ = Clock::now();
  double fps_ = 0.0;
  int fps_frames_ = 0;

  void set_status(const std::string& s, bool error) {
    status_ = s;
    status_is_error_ = error;
    status_time_ = Clock::now();
    if (error || options_.frames > 0 || !options_.replay.empty()) std::cerr << "fxplorer view: " << s << '\n';
  }
  void open_document(Graph graph, const fs::path& path);
  // A graph file read from `path`: a shipped example opens as a template (no path: Ctrl+S goes
  // to Save As, model/new_graph.h), any other as itself.
  void open_loaded(Graph graph, const fs::path& path, bool at_start = false);
  bool open_file(const fs::path& path);
  void request_open(const fs::path& path);
  void request_new();  // File > New (Ctrl+N), through the unsaved-changes prompt
  void new_document();
  // Save As's first suggestion: the document's path, else beside the user's graphs.
  fs::path save_as_suggestion() const;
  void continue_pending();
  void commit_camera();
  void reload_node_library();
  void autosave();
  void remove_recovery();  // after a save, a discard, a clean exit (waits for a write in flight)
  void offer_recovery();
  void recover(const editor::Recovery& r);
  void draw_unsaved_prompt();
  void draw_recovery_prompt();
  void draw_status_line(float height);
  void add_recent(const fs::path& path);
  void rebuild();
  void set_display_program();  // after each rebuild: the renderer resolves with it
  void push_params();
  // The uniform program's fast constants (GeneratedShader::fast_constants) still hold the
  // graph's values; when an edit has moved one or animated it, "node.param" of it (else "").
  std::string moved_fast_constant() const;
  // The uniform program without fast constants, of the graph as it is.
  GeneratedShader general_uniform_program() const;
  // An edit moved a fast constant: the general uniform program becomes the viewer's (drawn at
  // once when the uniform program is), until the next rebuild.
  void use_general_uniform_program(const std::string& moved);
  void write_params();
  void push_camera();
  void on_change(Change change);
  void apply(const std::vector<editor::Command>& commands, bool merge, const std::string& group);
  void watch_files();
  void save(const fs::path& path);
  void undo();
  void redo();
  void draw_ui();
  void draw_menu();
  void draw_popups();
  bool camera_input(double dt);
  double surface_distance();
  void frame_fractal();
  editor::Viewport visible_viewport() const;
  void render_fractal(bool moving);
  // The code nodes whose loop guard fired in the picture (fx/code_node.h), kept while the document
  // stays at one revision: listed as problems ("loop guard") and on the status line.
  void report_loop_guards();
  std::vector<LoopGuardHit> loop_guard_hits_;
  long loop_guard_revision_ = -1;
  void write_window_screenshot(const fs::path& path);
  void screenshot(const fs::path& path, int w, int h, int samples);
  void step_screenshot(double budget_seconds);
  void cancel_screenshot();
  void poll_screenshot_write();
  void draw_screenshot_progress();
  void export_shader(const fs::path& path, Target target, bool bake);
  void apply_replay(const editor::ReplayFrame& frame);
  void begin_input_frame();
  void after_new_frame();
  // A key held since it was pressed over the picture (the camera's keys).
  bool camera_key(int glfw_key) const;
  // Keys for the panels that take them by hover: this frame's presses go to `t`.
  bool keys_for(editor::KeyTarget t) const { return key_target_ == t; }
  void load_recent();
  // The panels drawn each frame, in this order (draw_ui); a new panel adds a flag above and a
  // line there.
  void draw_nodes_panel(ImGuiCond layout, float status_h, float inspector_w, float nodes_h);
  void draw_inspector_panel(ImGuiCond layout, float menu_h, float status_h, float inspector_w);
  void draw_problems_panel(float menu_h);
  void draw_shortcuts_window(float menu_h);
  void draw_library_panel(float menu_h);
  void toggle_library();
  void draw_timeline_panel(ImGuiCond layout, float status_h, float inspector_w, float nodes_h);
  void push_animation();          // the animated params (and an animated camera) at timeline_.time()
  void push_animated_uniforms();  // the same without restarting the accumulation (a baked program swapped in)
  void key_camera();
  void record_panel();
  void global_shortcuts();
  void update_title();
};

}  // namespace fx::viewer
