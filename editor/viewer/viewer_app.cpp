// The viewer: one loop that polls input (GLFW or a replay file), draws the ImGui panels, applies
// their commands to the document, regenerates the shader on topology changes (keeping the last
// good one on errors), and accumulates the fractal progressively behind the panels.
#include "viewer/viewer_app.h"

#include <epoxy/gl.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>
#include <imgui_internal.h>  // ErrorCheckEndFrameRecover: the frame's exception boundary

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <thread>
#include <utility>

#include "fx/codegen.h"
#include "fx/distance_probe.h"
#include "fx/glsl_validator.h"
#include "fx/graph_io.h"
#include "fx/image_io.h"
#include "fx/renderer.h"
#include "model/auto_layout.h"
#include "model/camera.h"
#include "model/editor_document.h"
#include "model/framing.h"
#include "model/vec3_math.h"
#include "model/input_replay.h"
#include "model/recovery.h"
#include "viewer/file_browser.h"
#include "viewer/fonts.h"
#include "viewer/inspector.h"
#include "viewer/node_canvas.h"
#include "viewer/node_previews.h"
#include "viewer/progressive_view.h"
#include "viewer/problems_panel.h"

namespace fx::viewer {

namespace fs = std::filesystem;
using editor::Change;
using Clock = std::chrono::steady_clock;

namespace {

double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

std::vector<std::string> dropped_files;
void on_drop(GLFWwindow*, int count, const char** paths) {
  for (int i = 0; i < count; ++i) dropped_files.emplace_back(paths[i]);
}

int glfw_key(const std::string& name) {
  if (name.size() == 1 && std::isalpha(static_cast<unsigned char>(name[0]))) return GLFW_KEY_A + (std::tolower(name[0]) - 'a');
  if (name.size() == 1 && std::isdigit(static_cast<unsigned char>(name[0]))) return GLFW_KEY_0 + (name[0] - '0');
  if (name.size() >= 2 && name[0] == 'f' && std::isdigit(static_cast<unsigned char>(name[1]))) return GLFW_KEY_F1 + std::atoi(name.c_str() + 1) - 1;
  static const std::map<std::string, int> named = {
      {"delete", GLFW_KEY_DELETE}, {"backspace", GLFW_KEY_BACKSPACE}, {"tab", GLFW_KEY_TAB}, {"enter", GLFW_KEY_ENTER},
      {"escape", GLFW_KEY_ESCAPE}, {"space", GLFW_KEY_SPACE}, {"up", GLFW_KEY_UP}, {"down", GLFW_KEY_DOWN},
      {"left", GLFW_KEY_LEFT}, {"right", GLFW_KEY_RIGHT}, {"pageup", GLFW_KEY_PAGE_UP}, {"pagedown", GLFW_KEY_PAGE_DOWN},
      {"plus", GLFW_KEY_EQUAL}, {"minus", GLFW_KEY_MINUS}, {"home", GLFW_KEY_HOME}, {"end", GLFW_KEY_END}};
  auto it = named.find(name);
  return it == named.end() ? -1 : it->second;
}

fs::path config_dir() {
  if (const char* x = std::getenv("XDG_CONFIG_HOME"); x && *x) return fs::path(x) / "fxplorer";
  if (const char* h = std::getenv("HOME"); h && *h) return fs::path(h) / ".config" / "fxplorer";
  return {};
}

std::optional<fs::file_time_type> mtime(const fs::path& p) {
  std::error_code ec;
  auto t = fs::last_write_time(p, ec);
  if (ec) return std::nullopt;
  return t;
}

// A fingerprint of every node file in the watched folders (paths + mtimes).
std::string node_dirs_stamp(const std::vector<fs::path>& dirs) {
  std::string stamp;
  for (const auto& dir : dirs) {
    std::error_code ec;
    for (auto it = fs::recursive_directory_iterator(dir, ec); !ec && it != fs::recursive_directory_iterator(); it.increment(ec))
      if (it->path().extension() == ".glsl")
        if (auto t = mtime(it->path())) stamp += it->path().string() + std::to_string(t->time_since_epoch().count()) + ";";
  }
  return stamp;
}

std::string first_line(const std::string& s) { return s.substr(0, s.find('\n')); }

// Camera moves less than this apart (wheel notches, key taps) are one undo step.
constexpr double kCameraMergeSeconds = 0.6;
// An error on the status line fades after this long; the problems panel keeps the current ones.
constexpr double kStatusErrorSeconds = 8.0;

// `text` cut with "..." to fit `width` pixels of the current font.
std::string fit_width(const std::string& text, float width) {
  if (ImGui::CalcTextSize(text.c_str()).x <= width) return text;
  size_t lo = 0, hi = text.size();
  while (lo < hi) {
    size_t mid = (lo + hi + 1) / 2;
    if (ImGui::CalcTextSize((text.substr(0, mid) + "...").c_str()).x <= width) lo = mid;
    else hi = mid - 1;
  }
  return text.substr(0, lo) + "...";
}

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
  std::unique_ptr<DistanceProbe> probe_;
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

  // The live camera goes into the document when a gesture ends (commit_camera).
  bool camera_gesture_ = false;
  Clock::time_point last_camera_commit_{};
  std::optional<editor::SetCamera> file_camera_;  // the camera the graph file holds

  // What waits on the unsaved-changes prompt, and whether a Save As goes on with it.
  enum class Pending { None, Close, Open };
  Pending pending_ = Pending::None;
  fs::path pending_path_;
  bool want_unsaved_prompt_ = false, continue_after_save_as_ = false;

  // Autosave and recovery.
  std::optional<editor::RecoveryFile> recovery_;
  long autosaved_revision_ = -1;
  Clock::time_point last_autosave_{};
  std::optional<editor::Recovery> offered_recovery_;
  bool want_recovery_prompt_ = false;
  std::string injected_throw_;  // replay `throw`: tests the exception boundary

  // progressive display
  std::unique_ptr<ProgressiveView> progressive_;
  std::unique_ptr<NodePreviews> previews_;  // thumbnails on the canvas, rendered when idle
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
  long long shot_frames_total_ = 0;
  editor::PresentedFrames presented_;

  // files
  std::optional<fs::file_time_type> graph_mtime_;
  std::string node_stamp_;
  std::vector<fs::path> watched_dirs_;
  Clock::time_point last_poll_ = Clock::now();
  std::vector<std::string> recent_;

  // panels
  bool show_nodes_ = true, show_inspector_ = true, show_status_ = true, show_problems_ = false;
  std::vector<std::array<float, 4>> panel_rects_;  // x0 y0 x1 y1 of the panels drawn this frame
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
  bool open_file(const fs::path& path);
  void request_open(const fs::path& path);
  void continue_pending();
  void commit_camera();
  void reload_node_library();
  void autosave();
  void offer_recovery();
  void recover(const editor::Recovery& r);
  void draw_unsaved_prompt();
  void draw_recovery_prompt();
  void draw_status_line(float height);
  void add_recent(const fs::path& path);
  void rebuild();
  void push_params();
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
  void write_window_screenshot(const fs::path& path);
  void screenshot(const fs::path& path, int w, int h, int samples);
  void step_screenshot(double budget_seconds);
  void cancel_screenshot();
  void draw_screenshot_progress();
  void export_shader(const fs::path& path, Target target, bool bake);
  void apply_replay(const editor::ReplayFrame& frame);
  void update_title();
};

void Viewer::add_recent(const fs::path& path) {
  std::string p = fs::absolute(path).lexically_normal().string();
  std::erase(recent_, p);
  recent_.insert(recent_.begin(), p);
  if (recent_.size() > 10) recent_.resize(10);
  fs::path dir = config_dir();
  if (dir.empty() || options_.frames > 0) return;  // tests leave the user's config alone
  std::error_code ec;
  fs::create_directories(dir, ec);
  std::string text;
  for (const auto& r : recent_) text += r + "\n";
  try {
    write_file_atomically(dir / "recent.txt", text);
  } catch (const std::exception&) {
  }
}

void Viewer::open_document(Graph graph, const fs::path& path) {
  doc_ = std::make_unique<editor::EditorDocument>(library_, std::move(graph), path);
  graph_mtime_ = path.empty() ? std::nullopt : mtime(path);
  camera_gesture_ = false;
  file_camera_ = doc_->camera();
  if (file_camera_) camera_.set(file_camera_->position, file_camera_->target);
  problems_.clear("reload");
  problems_.clear("load");
  if (!path.empty()) add_recent(path);
  canvas_.fit_on_next_draw();
  rebuild();
  update_title();
}

bool Viewer::open_file(const fs::path& path) {
  try {
    Graph g;
    if (looks_like_image_file(path)) {
      auto json = read_embedded_graph(path);
      if (!json) throw std::runtime_error(path.string() + ": the image carries no fxplorer graph");
      g = parse_graph(*json, path.string(), library_);
      open_document(std::move(g), {});
      set_status("opened the graph embedded in " + path.string() + " (Save As to keep it)", false);
    } else {
      g = load_graph_file(path, library_);
      open_document(std::move(g), path);
      set_status("opened " + path.string(), false);
    }
    return true;
  } catch (const InputError& e) {
    problems_.set("load", e.diagnostics());  // listed until an open succeeds
    set_status(e.diagnostics().empty() ? e.what() : e.diagnostics().front().to_string(), true);
  } catch (const std::exception& e) {
    problems_.set("load", {{path.string(), 0, 0, "", "", e.what()}});
    set_status(e.what(), true);
  }
  return false;
}

void Viewer::update_title() {
  std::string name = doc_->path().empty() ? "untitled" : doc_->path().filename().string();
  std::string title = "fxplorer - " + name + (doc_->dirty() ? " *" : "");
  if (title != title_) {
    glfwSetWindowTitle(window_, title.c_str());
    title_ = title;
  }
}

// Topology changed: validate, generate, check with glslang, compile. Any failure names nodes and
// keeps the last good shader (and image) on screen.
void Viewer::rebuild() {
  restart_ = true;
  const std::string file = doc_->path().string();
  for (const char* source : {"graph", "glslang", "GL driver"}) problems_.clear(source);
  node_errors_ = problems_.by_node();
  auto fail = [&](const char* source, const std::vector<Diagnostic>& ds, const std::string& what) {
    problems_.set(source, ds);
    node_errors_ = problems_.by_node();
    set_status(what + (ds.empty() ? "" : ": " + ds.front().to_string()) + (has_shader_ ? " (showing the last good image)" : ""), true);
  };
  auto problems = validate_graph(doc_->graph(), library_, file);
  if (!problems.empty()) return fail("graph", problems, "graph not valid");
  try {
    GeneratedShader shader = generate_shader(doc_->graph(), library_);
    ValidationResult checked = validate_generated(shader, GlslDialect::Desktop450);
    if (!checked.ok) {
      std::vector<Diagnostic> ds;
      for (const auto& e : checked.errors) ds.push_back(shader_error_diagnostic(shader, e.line, e.message, file));
      return fail("glslang", ds, "shader does not compile");
    }
    renderer_->set_shader(shader);
    shader_ = std::move(shader);
    has_shader_ = true;
    if (!probe_->set_graph(doc_->graph(), library_)) std::cerr << "fxplorer view: the distance probe did not build; fly speed follows the target distance\n";
    push_params();
    push_camera();
    if (status_is_error_) set_status("ok", false);
  } catch (const ShaderBuildError& e) {
    fail("GL driver", e.diagnostics(), "the GL driver refused the shader");
  } catch (const InputError& e) {
    fail("graph", e.diagnostics(), "cannot generate the shader");
  }
}

void Viewer::push_params() {
  if (!has_shader_) return;
  const Graph& g = doc_->graph();
  for (const ParamSlot& slot : shader_.params) {
    const Node* node = g.find(slot.node_id);
    const NodeDef* def = node ? library_.find(node->type) : nullptr;
    const ParamDef* p = def ? def->find_param(slot.param) : nullptr;
    if (!p || (slot.node_id == g.output && slot.param.rfind("camera_", 0) == 0)) continue;
    auto v = value_components(editor::param_value(*node, *p), p->options);
    try {
      renderer_->set_param(slot.uniform, v);
      probe_->set_param(slot.uniform, v);
    } catch (const std::exception& e) {
      set_status(slot.uniform + ": " + e.what(), true);
    }
  }
  restart_ = true;
}

void Viewer::push_camera() {
  if (!has_shader_) return;
  const std::string& out = doc_->graph().output;
  auto set = [&](const char* param, const editor::Vec3& v) {
    if (const ParamSlot* s = shader_.find_param(out, param)) {
      std::vector<double> c(v.begin(), v.end());
      renderer_->set_param(s->uniform, c);
      probe_->set_param(s->uniform, c);
    }
  };
  set("camera_position", camera_.position());
  set("camera_target", camera_.target());
  restart_ = true;
}

void Viewer::on_change(Change change) {
  if (editor::has(change, Change::Topology)) rebuild();
  else if (editor::has(change, Change::Params)) push_params();
  // The document's camera is the view (the live camera was committed before the edit), so only
  // an edit of the camera itself moves it: undo, redo, a reload, the inspector.
  if (auto c = doc_->camera(); c && change != Change::None && (c->position != camera_.position() || c->target != camera_.target())) {
    camera_.set(c->position, c->target);
    push_camera();
  }
  update_title();
}

void Viewer::commit_camera() {
  if (!camera_gesture_) return;
  camera_gesture_ = false;
  if (!doc_->camera()) return;
  if (seconds_since(last_camera_commit_) > kCameraMergeSeconds) doc_->seal();
  last_camera_commit_ = Clock::now();
  apply({editor::SetCamera{camera_.position(), camera_.target()}}, true, "");
}

void Viewer::apply(const std::vector<editor::Command>& commands, bool merge, const std::string& group) {
  if (commands.empty()) return;
  commit_camera();  // an edit starts from the view on screen
  try {
    if (!group.empty() && commands.size() > 1) on_change(doc_->apply_group(commands, group));
    else
      for (const auto& c : commands) on_change(doc_->apply(c, merge));
  } catch (const std::invalid_argument& e) {
    set_status(e.what(), true);  // refused: the document is as it was
  } catch (const std::exception& e) {
    set_status(std::string("edit failed: ") + e.what(), true);
  }
}

void Viewer::undo() {
  commit_camera();
  if (!doc_->can_undo()) return;
  std::string label = doc_->undo_label();
  on_change(doc_->undo());
  set_status("undo " + label, false);
}
void Viewer::redo() {
  commit_camera();
  if (!doc_->can_redo()) return;
  std::string label = doc_->redo_label();
  on_change(doc_->redo());
  set_status("redo " + label, false);
}

// Polled ~4 times a second: the graph file (an external edit becomes an undoable step; a broken
// or half-written file leaves everything as it is and says why) and the node folders.
void Viewer::watch_files() {
  if (seconds_since(last_poll_) < 0.25) return;
  last_poll_ = Clock::now();
  if (!watched_dirs_.empty()) {
    std::string stamp = node_dirs_stamp(watched_dirs_);
    if (!node_stamp_.empty() && stamp != node_stamp_) reload_node_library();
    node_stamp_ = stamp;
  }
  if (doc_->path().empty()) return;
  auto t = mtime(doc_->path());
  if (!t || t == graph_mtime_) return;
  graph_mtime_ = t;
  try {
    Graph g = load_graph_file(doc_->path(), library_);
    problems_.clear("reload");
    node_errors_ = problems_.by_node();
    commit_camera();
    // An external edit that leaves the file's camera alone keeps the view the user has.
    const auto in_file = editor::graph_camera(g, library_);
    const auto view = doc_->camera();
    const bool keep_view = in_file && view && in_file == file_camera_ && in_file != view;
    file_camera_ = in_file;
    if (keep_view) editor::put_camera(g, *view);
    if (serialize_graph(g) == serialize_graph(doc_->graph())) {
      if (status_is_error_) rebuild();
      return;
    }
    on_change(doc_->apply(editor::ReplaceGraph{g, "reload " + doc_->path().filename().string()}));
    if (!keep_view) doc_->mark_saved();  // the document is what the file says now
    update_title();
    if (!status_is_error_) set_status("reloaded " + doc_->path().string() + " (Ctrl+Z undoes the reload)", false);
  } catch (const InputError& e) {
    problems_.set("reload", e.diagnostics());
    node_errors_ = problems_.by_node();
    set_status("reload failed, keeping the last good graph: " +
                   (e.diagnostics().empty() ? std::string(e.what()) : e.diagnostics().front().to_string()),
               true);
  } catch (const std::exception& e) {
    set_status(std::string("reload failed: ") + e.what(), true);
  }
}

// A node file changed: the library is rebuilt aside and replaces the old one only when whole, so
// a broken node file (or a throw from its metadata) keeps the last good library and shader.
void Viewer::reload_node_library() {
  std::vector<Diagnostic> problems;
  try {
    NodeLibrary fresh;
    if (options_.source_node_dir.empty()) {
      fresh = options_.load_library();
    } else {
      fresh.add_directory(options_.source_node_dir, problems);
      for (const auto& dir : options_.user_node_dirs) fresh.add_directory(dir, problems);
    }
    library_ = std::move(fresh);  // in place: the document holds a pointer to library_
  } catch (const InputError& e) {
    problems_.set("node files", e.diagnostics());
    node_errors_ = problems_.by_node();
    return set_status("node library reload failed, keeping the last good one: " +
                          (e.diagnostics().empty() ? std::string(e.what()) : e.diagnostics().front().to_string()),
                      true);
  } catch (const std::exception& e) {
    problems_.set("node files", {{"", 0, 0, "", "", e.what()}});
    node_errors_ = problems_.by_node();
    return set_status(std::string("node library reload failed, keeping the last good one: ") + e.what(), true);
  }
  problems_.set("node files", problems);
  if (!problems.empty()) set_status("node file skipped: " + problems.front().to_string(), true);
  else set_status("node library reloaded", false);
  rebuild();
}

void Viewer::save(const fs::path& path) {
  try {
    commit_camera();
    doc_->save(path);
    file_camera_ = doc_->camera();
    if (recovery_) recovery_->remove();
    graph_mtime_ = mtime(doc_->path());
    add_recent(doc_->path());
    set_status("saved " + doc_->path().string(), false);
  } catch (const std::exception& e) {
    set_status(std::string("save failed: ") + e.what(), true);
  }
  update_title();
}

double Viewer::surface_distance() {
  auto d = probe_->distances({camera_.position()});
  if (d.empty() || !std::isfinite(d[0])) return std::max(1e-3, camera_.distance() * 0.5);
  return std::max(1e-5, static_cast<double>(std::abs(d[0])));
}

editor::Viewport Viewer::visible_viewport() const {
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  std::vector<std::array<double, 4>> panels;
  for (const auto& r : panel_rects_) panels.push_back({r[0], r[1], r[2], r[3]});
  return editor::uncovered_part(display.x, display.y, ImGui::GetFrameHeight(), panels);
}

// F over the fractal: sphere-trace rays from a sphere of directions about the camera target through
// the distance probe to find the surface's extent (editor/model/framing.h), then frame it in the
// part of the window the panels leave visible, keeping the viewing direction.
void Viewer::frame_fractal() {
  const auto t0 = Clock::now();
  int queries = 0;
  editor::DistanceBatch probe = [&](const std::vector<editor::Vec3>& points) {
    ++queries;
    std::vector<float> d = probe_->distances(points);
    return std::vector<double>(d.begin(), d.end());
  };
  editor::ExtentOptions options;
  options.around = camera_.target();
  options.start_radius = std::max(100.0, 4.0 * (camera_.distance() + editor::len(camera_.target())));
  const auto extent = editor::measure_surface(probe, options);
  if (!extent) return set_status("F: no surface found within " + std::to_string(int(options.start_radius)) + " of the target", false);
  editor::Viewport view = visible_viewport();
  const Graph& g = doc_->graph();
  if (const Node* render = g.find(g.output))
    if (const NodeDef* def = library_.find(render->type); def && def->find_param("fov")) {
      auto v = value_components(editor::param_value(*render, *def->find_param("fov")));
      if (!v.empty()) view.fov_degrees = v[0];
    }
  const editor::CameraPose pose =
      editor::frame_sphere(extent->centre, extent->radius, editor::sub(camera_.target(), camera_.position()), view);
  camera_.mode = editor::Camera::Mode::Orbit;
  camera_.set(pose.position, pose.target);
  push_camera();
  camera_gesture_ = true;  // one undo step of its own
  last_camera_commit_ = {};
  commit_camera();
  char text[200];
  std::snprintf(text, sizeof text, "framed a radius of %.3f about (%.2f, %.2f, %.2f): %d of %d rays hit (%d probe queries, %.0f ms)",
                extent->radius, extent->centre[0], extent->centre[1], extent->centre[2], extent->hits, extent->rays, queries,
                1000.0 * seconds_since(t0));
  set_status(text, false);
}

// Mouse and keys on the fractal (not over a panel). Returns whether the camera moved.
bool Viewer::camera_input(double dt) {
  ImGuiIO& io = ImGui::GetIO();
  bool moved = false;
  if (!io.WantCaptureMouse) {
    if (ImGui::IsMouseDragging(ImGuiMouseButton_Left, 0.0f) && (io.MouseDelta.x != 0 || io.MouseDelta.y != 0)) {
      if (camera_.mode == editor::Camera::Mode::Orbit) camera_.orbit(io.MouseDelta.x, io.MouseDelta.y);
      else camera_.look(io.MouseDelta.x, io.MouseDelta.y);
      moved = true;
    }
    if (ImGui::IsMouseDragging(ImGuiMouseButton_Right, 0.0f) && (io.MouseDelta.x != 0 || io.MouseDelta.y != 0)) {
      camera_.look(io.MouseDelta.x, io.MouseDelta.y);
      moved = true;
    }
    if (io.MouseWheel != 0.0f) {
      camera_.zoom(io.MouseWheel);
      moved = true;
    }
  }
  if (!io.WantTextInput && !io.KeyCtrl) {
    editor::FlyKeys keys;
    keys.forward = ImGui::IsKeyDown(GLFW_KEY_W);
    keys.back = ImGui::IsKeyDown(GLFW_KEY_S);
    keys.left = ImGui::IsKeyDown(GLFW_KEY_A);
    keys.right = ImGui::IsKeyDown(GLFW_KEY_D);
    keys.up = ImGui::IsKeyDown(GLFW_KEY_E);
    keys.down = ImGui::IsKeyDown(GLFW_KEY_Q);
    keys.fast = io.KeyShift;
    if (keys.any()) {
      camera_.fly(keys, std::min(dt, 0.1), surface_distance());
      moved = true;
    }
    const bool zoom_in = ImGui::IsKeyDown(GLFW_KEY_EQUAL) || ImGui::IsKeyDown(GLFW_KEY_KP_ADD) || ImGui::IsKeyDown(GLFW_KEY_PAGE_UP);
    const bool zoom_out = ImGui::IsKeyDown(GLFW_KEY_MINUS) || ImGui::IsKeyDown(GLFW_KEY_KP_SUBTRACT) || ImGui::IsKeyDown(GLFW_KEY_PAGE_DOWN);
    if (zoom_in || zoom_out) {
      camera_.zoom((zoom_in ? 3.0 : -3.0) * std::min(dt, 0.1));
      moved = true;
    }
    if (ImGui::IsKeyPressed(GLFW_KEY_F, false) && !ImGui::IsAnyItemActive() && !canvas_.hovered()) frame_fractal();
    if (ImGui::IsKeyPressed(GLFW_KEY_V, false)) {
      camera_.mode = camera_.mode == editor::Camera::Mode::Orbit ? editor::Camera::Mode::Fly : editor::Camera::Mode::Orbit;
      set_status(camera_.mode == editor::Camera::Mode::Orbit ? "orbit camera" : "fly camera: drag to look, WASD/QE to fly", false);
    }
  }
  // A gesture (drag, fly, zoom keys, wheel notches) becomes one document edit when it ends.
  if (moved) camera_gesture_ = true;
  const bool held = ImGui::IsMouseDown(ImGuiMouseButton_Left) || ImGui::IsMouseDown(ImGuiMouseButton_Right);
  if (camera_gesture_ && !moved && !held) commit_camera();
  if (options_.orbit_demo) {  // a measurement, not an edit
    camera_.orbit(4.0, 0.0);
    moved = true;
  }
  if (moved) push_camera();
  return moved;
}

// The progressive display (ProgressiveView) gets the frame's render budget, unless a menu or
// popup is open (the UI comes first). An F12 job takes the budget two frames in three, so the
// view still sharpens meanwhile; a moving camera still gets its low-resolution pass.
void Viewer::render_fractal(bool moving) {
  int fw = 0, fh = 0;
  glfwGetFramebufferSize(window_, &fw, &fh);
  if (fw <= 0 || fh <= 0 || !has_shader_) return;
  const bool popup_open = ImGui::IsPopupOpen(nullptr, ImGuiPopupFlags_AnyPopupId | ImGuiPopupFlags_AnyPopupLevel);
  const bool job_turn = shot_ != nullptr && (moving || shot_->turns++ % 3 != 2);
  progressive_->frame({fw, fh, moving, popup_open, job_turn && !moving, last_frame_seconds_, glfwGetTime()});
  restart_ = false;
  if (show_previews_)
    previews_->update(doc_->graph(), doc_->library(), !moving && !shot_ && !popup_open && progressive_->scale() >= 1.0);
  if (job_turn && !popup_open) step_screenshot(progressive_->budget());
}

void Viewer::write_window_screenshot(const fs::path& path) {
  int w = 0, h = 0;
  glfwGetFramebufferSize(window_, &w, &h);
  std::vector<float> rows(static_cast<size_t>(w) * h * 4);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  glReadBuffer(GL_BACK);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, w, h, GL_RGBA, GL_FLOAT, rows.data());
  Image image(w, h);
  for (int y = 0; y < h; ++y)
    std::copy_n(rows.data() + static_cast<size_t>(h - 1 - y) * w * 4, static_cast<size_t>(w) * 4, image.pixel(0, y));
  for (size_t i = 3; i < image.rgba.size(); i += 4) image.rgba[i] = 1.0f;
  try {
    write_image(image, path, ImageFormat::Png, {serialize_graph(doc_->graph()), std::string("fxplorer view")});
    set_status("window screenshot " + path.string(), false);
  } catch (const std::exception& e) {
    set_status(e.what(), true);
  }
}

// F12: a RenderJob with the graph embedded in the PNG, stepped a frame budget at a time so the
// UI stays live; it keeps the params it started with, whatever is edited meanwhile.
void Viewer::screenshot(const fs::path& path, int w, int h, int samples) {
  if (!has_shader_) return set_status("no image to save", true);
  if (shot_) return set_status("a screenshot is already rendering (Escape cancels it)", true);
  try {
    commit_camera();
    RenderSettings settings;
    settings.width = w;
    settings.height = h;
    settings.samples = samples;
    // Small tiles and a draw budget under the frame's: no draw holds a UI frame up for long.
    settings.tile_size = 128;
    settings.draw_budget = editor::kMinFrameBudget;
    auto job = std::make_unique<ScreenshotJob>();
    job->job = std::make_unique<RenderJob>(*renderer_, settings);
    job->path = path;
    job->graph_json = serialize_graph(doc_->graph());
    job->started = Clock::now();
    shot_ = std::move(job);
    set_status("rendering " + path.string() + " (" + std::to_string(w) + "x" + std::to_string(h) + ", " +
                   std::to_string(samples) + " samples)",
               false);
  } catch (const std::exception& e) {
    set_status(std::string("screenshot failed: ") + e.what(), true);
  }
  update_title();
}

void Viewer::step_screenshot(double budget_seconds) {
  const auto t0 = Clock::now();
  try {
    ++shot_->frames;
    ++shot_frames_total_;
    const bool done = shot_->job->step(budget_seconds);
    progressive_->add_work(seconds_since(t0));
    if (!done) return;
    const Image image = shot_->job->take_image();
    auto format = image_format_from_path(shot_->path).value_or(ImageFormat::Png);
    write_image(image, shot_->path, format, {shot_->graph_json, std::string("fxplorer view")});
    set_status("saved " + shot_->path.string() + " (" + std::to_string(image.width) + "x" + std::to_string(image.height) +
                   ", " + std::to_string(seconds_since(shot_->started)).substr(0, 4) + " s, " +
                   std::to_string(shot_->frames) + " UI frames meanwhile)",
               false);
  } catch (const std::exception& e) {
    set_status(std::string("screenshot failed: ") + e.what(), true);
  }
  shot_.reset();
  update_title();
}

void Viewer::cancel_screenshot() {
  if (!shot_) return;
  shot_->job->cancel();
  set_status("screenshot cancelled: " + shot_->path.string() + " not written", false);
  shot_.reset();
}

void Viewer::draw_screenshot_progress() {
  if (!shot_) return;
  const RenderProgress p = shot_->job->progress();
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos({display.x * 0.5f, display.y - 40.0f}, ImGuiCond_Always, {0.5f, 1.0f});
  ImGui::SetNextWindowBgAlpha(0.9f);
  if (ImGui::Begin("Screenshot job", nullptr,
                   ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings)) {
    const float fraction = p.passes_total > 0 ? static_cast<float>(p.passes_done) / static_cast<float>(p.passes_total) : 0.0f;
    const std::string label = "tile " + std::to_string(std::min(p.tile + 1, p.tiles)) + "/" + std::to_string(p.tiles);
    ImGui::Text("Rendering %s", shot_->path.filename().string().c_str());
    ImGui::ProgressBar(fraction, {320.0f, 0.0f}, label.c_str());
    ImGui::SameLine();
    if (ImGui::Button("Cancel")) cancel_screenshot();
  }
  ImGui::End();
  const bool popup_open = ImGui::IsPopupOpen(nullptr, ImGuiPopupFlags_AnyPopupId | ImGuiPopupFlags_AnyPopupLevel);
  if (shot_ && !popup_open && !ImGui::GetIO().WantTextInput && ImGui::IsKeyPressed(GLFW_KEY_ESCAPE, false)) cancel_screenshot();
}

void Viewer::export_shader(const fs::path& path, Target target, bool bake) {
  try {
    commit_camera();
    GeneratedShader s = generate_shader(doc_->graph(), library_, {target, bake});
    ValidationResult checked = validate_generated(s);
    if (!checked.ok) throw std::runtime_error("glslang: " + (checked.errors.empty() ? checked.log : checked.errors.front().message));
    write_file_atomically(path, s.source);
    set_status("exported " + path.string(), false);
  } catch (const InputError& e) {
    set_status(e.diagnostics().empty() ? e.what() : e.diagnostics().front().to_string(), true);
  } catch (const std::exception& e) {
    set_status(std::string("export failed: ") + e.what(), true);
  }
  update_title();
}

void Viewer::draw_menu() {
  if (!ImGui::BeginMainMenuBar()) return;
  if (ImGui::BeginMenu("File")) {
    if (ImGui::MenuItem("Open...", "Ctrl+O")) want_open_ = true;
    if (ImGui::BeginMenu("Open Recent", !recent_.empty())) {
      for (const auto& r : recent_)
        if (ImGui::MenuItem(r.c_str())) request_open(r);
      ImGui::EndMenu();
    }
    if (ImGui::MenuItem("Save", "Ctrl+S")) doc_->path().empty() ? void(want_save_as_ = true) : save({});
    if (ImGui::MenuItem("Save As...", "Ctrl+Shift+S")) want_save_as_ = true;
    ImGui::Separator();
    if (ImGui::MenuItem("Screenshot...", "F12")) want_shot_ = true;
    if (ImGui::MenuItem("Export shader...")) want_export_ = true;
    ImGui::Separator();
    if (ImGui::MenuItem("Quit", "Ctrl+Q")) glfwSetWindowShouldClose(window_, GLFW_TRUE);
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Edit")) {
    if (ImGui::MenuItem(("Undo " + doc_->undo_label()).c_str(), "Ctrl+Z", false, doc_->can_undo())) undo();
    if (ImGui::MenuItem(("Redo " + doc_->redo_label()).c_str(), "Ctrl+Shift+Z", false, doc_->can_redo())) redo();
    ImGui::Separator();
    if (ImGui::MenuItem("Add node...", "Space")) canvas_.open_add_menu();
    if (ImGui::MenuItem("Tidy layout")) {
      auto moves = editor::tidy_layout_commands(doc_->graph(), library_);
      if (moves.empty()) set_status("the layout is already tidy", false);
      apply(moves, false, "tidy layout");
      doc_->seal();
    }
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("View")) {
    ImGui::MenuItem("Node editor", nullptr, &show_nodes_);
    ImGui::MenuItem("Inspector", nullptr, &show_inspector_);
    ImGui::MenuItem("Status line", nullptr, &show_status_);
    ImGui::MenuItem("Problems", "Ctrl+Shift+M", &show_problems_);
    ImGui::Separator();
    if (ImGui::MenuItem("Frame the fractal", "F")) frame_fractal();
    if (ImGui::MenuItem("Frame all nodes", "Home")) canvas_.fit_on_next_draw();
    ImGui::MenuItem("Param ports on nodes", nullptr, &canvas_.show_param_ports);
    ImGui::MenuItem("Node previews", nullptr, &show_previews_);
    if (ImGui::MenuItem("Frame selected nodes", "F (over the canvas)")) canvas_.frame_selected_on_next_draw();
    bool fly = camera_.mode == editor::Camera::Mode::Fly;
    if (ImGui::MenuItem("Fly camera", "V", &fly)) camera_.mode = fly ? editor::Camera::Mode::Fly : editor::Camera::Mode::Orbit;
    ImGui::EndMenu();
  }
  ImGui::EndMainMenuBar();
}

void Viewer::draw_popups() {
  auto path_popup = [&](bool& want, const char* id, const char* button, auto&& action) {
    if (want) {
      ImGui::OpenPopup(id);
      std::string init = doc_->path().empty() ? "untitled.json" : doc_->path().string();
      if (std::string(id) == "Screenshot")
        init = (doc_->path().empty() ? fs::path("screenshot") : fs::path(doc_->path()).replace_extension("")).string() + "-shot.png";
      if (std::string(id) == "Export shader") init = fs::path(init).replace_extension(".frag").string();
      std::snprintf(path_buf_, sizeof path_buf_, "%s", init.c_str());
      want = false;
    }
    if (ImGui::BeginPopupModal(id, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
      ImGui::SetNextItemWidth(420);
      ImGui::InputText("path", path_buf_, sizeof path_buf_);
      browser_took_ = false;
      action();
      if (ImGui::Button(button) || ImGui::IsKeyPressed(GLFW_KEY_ENTER) || browser_took_) {
        ImGui::CloseCurrentPopup();
        ImGui::EndPopup();
        return true;
      }
      ImGui::SameLine();
      if (ImGui::Button("Cancel") || ImGui::IsKeyPressed(GLFW_KEY_ESCAPE)) ImGui::CloseCurrentPopup();
      ImGui::EndPopup();
    }
    return false;
  };
  // Prompts asked for during the last frame open now, so the key that asked does not answer them.
  if (want_unsaved_prompt_) {
    ImGui::OpenPopup("Unsaved changes");
    want_unsaved_prompt_ = false;
  }
  if (want_recovery_prompt_) {
    ImGui::OpenPopup("Recover");
    want_recovery_prompt_ = false;
  }
  auto browse = [&] { browser_took_ = browser_.draw(path_buf_, sizeof path_buf_); };
  if (path_popup(want_open_, "Open", "Open", browse)) request_open(path_buf_);
  if (path_popup(want_save_as_, "Save As", "Save", browse)) {
    save(path_buf_);
    if (continue_after_save_as_ && !doc_->dirty()) continue_pending();
    continue_after_save_as_ = false;
  }
  if (continue_after_save_as_ && !want_save_as_ && !ImGui::IsPopupOpen("Save As")) {
    continue_after_save_as_ = false;  // Save As was cancelled: so is what waited on it
    pending_ = Pending::None;
  }
  if (path_popup(want_shot_, "Screenshot", "Render", [&] {
        ImGui::InputInt2("size", shot_size_);
        ImGui::InputInt("samples", &shot_samples_);
      }))
    screenshot(path_buf_, std::max(1, shot_size_[0]), std::max(1, shot_size_[1]), std::max(1, shot_samples_));
  // The exported targets of the codegen's table (fx/codegen_targets.h), as ImGui's "a\0b\0\0".
  std::vector<Target> exported;
  std::string choices;
  for (const TargetInfo& t : codegen_targets())
    if (t.exported) exported.push_back(t.target), choices += std::string(t.name) + '\0';
  if (path_popup(want_export_, "Export shader", "Export", [&] {
        ImGui::Combo("target", &export_target_, choices.c_str());
        ImGui::Checkbox("bake params into constants", &export_bake_);
      }))
    export_shader(path_buf_, exported.at(static_cast<size_t>(std::clamp(export_target_, 0, int(exported.size()) - 1))), export_bake_);

  draw_unsaved_prompt();
  draw_recovery_prompt();
}

void Viewer::request_open(const fs::path& path) {
  commit_camera();
  if (!doc_->dirty()) {
    open_file(path);
    return;
  }
  pending_ = Pending::Open;
  pending_path_ = path;
  want_unsaved_prompt_ = true;
}

// What waited on the unsaved-changes prompt, now that the changes are saved or discarded.
void Viewer::continue_pending() {
  const Pending what = pending_;
  pending_ = Pending::None;
  if (what == Pending::Close) glfwSetWindowShouldClose(window_, GLFW_TRUE);
  if (what == Pending::Open) open_file(pending_path_);
}

// Save / Discard / Cancel before anything replaces the document (open, open recent, a dropped
// file, closing). Cancel keeps the edits and their undo history.
void Viewer::draw_unsaved_prompt() {
  if (!ImGui::BeginPopupModal("Unsaved changes", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
  const std::string name = doc_->path().empty() ? "the graph" : doc_->path().filename().string();
  if (pending_ == Pending::Open)
    ImGui::Text("Save the changes to %s before opening %s?", name.c_str(), pending_path_.filename().string().c_str());
  else
    ImGui::Text("Save the changes to %s before closing?", name.c_str());
  const bool keys = !ImGui::GetIO().WantTextInput;
  if (ImGui::Button("Save (Enter)") || (keys && ImGui::IsKeyPressed(GLFW_KEY_ENTER, false))) {
    ImGui::CloseCurrentPopup();
    if (doc_->path().empty()) {
      want_save_as_ = true;
      continue_after_save_as_ = true;
    } else {
      save({});
      if (!doc_->dirty()) continue_pending();
      else pending_ = Pending::None;  // the save failed (the status says why): stay
    }
  }
  ImGui::SameLine();
  if (ImGui::Button("Discard (D)") || (keys && ImGui::IsKeyPressed(GLFW_KEY_D, false))) {
    ImGui::CloseCurrentPopup();
    if (recovery_) recovery_->remove();
    if (pending_ == Pending::Close) doc_->mark_saved();
    set_status("discarded the unsaved changes", false);
    continue_pending();
  }
  ImGui::SameLine();
  if (ImGui::Button("Cancel (Esc)") || (keys && ImGui::IsKeyPressed(GLFW_KEY_ESCAPE, false))) {
    ImGui::CloseCurrentPopup();
    pending_ = Pending::None;
    set_status("kept the unsaved changes", false);
  }
  ImGui::EndPopup();
}

// Samples, size, fps, saved state, the problem count (a button to the panel) and the last message:
// an error fades after a while (current problems stay in the panel), a long one is cut to fit.
void Viewer::draw_status_line(float height) {
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos({0, display.y - height});
  ImGui::SetNextWindowSize({display.x, height});
  ImGui::Begin("##status", nullptr, ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings);
  const ProgressiveView& view = *progressive_;
  int samples = has_shader_ ? view.samples() : 0;
  ImGui::Text("%s  %dx%d  samples %d/%d  %.1f fps  %s |", camera_.mode == editor::Camera::Mode::Orbit ? "orbit" : "fly",
              std::max(1, static_cast<int>(view.target_width() * view.scale())),
              std::max(1, static_cast<int>(view.target_height() * view.scale())), samples, view.sample_cap(), fps_,
              doc_->dirty() ? "modified" : "saved");
  if (!problems_.empty()) {
    ImGui::SameLine();
    const std::string count = std::to_string(problems_.items().size()) + (problems_.items().size() == 1 ? " problem" : " problems");
    ImGui::PushStyleColor(ImGuiCol_Button, ImVec4(0.55f, 0.15f, 0.15f, 1.0f));
    if (ImGui::SmallButton(count.c_str())) show_problems_ = !show_problems_;
    ImGui::PopStyleColor();
  }
  if (status_is_error_ && seconds_since(status_time_) > kStatusErrorSeconds) {
    status_.clear();
    status_is_error_ = false;
  }
  ImGui::SameLine();
  const std::string line = first_line(status_);
  const std::string shown = fit_width(line, ImGui::GetContentRegionAvail().x);
  if (status_is_error_) ImGui::TextColored({1.0f, 0.4f, 0.4f, 1.0f}, "%s", shown.c_str());
  else ImGui::TextDisabled("%s", shown.c_str());
  if (shown != status_ && ImGui::IsItemHovered()) ImGui::SetTooltip("%s", status_.substr(0, 2000).c_str());
  ImGui::End();
}

void Viewer::draw_ui() {
  ImGuiIO& io = ImGui::GetIO();
  const ImVec2 display = io.DisplaySize;
  draw_menu();
  const float menu_h = ImGui::GetFrameHeight();
  const float status_h = show_status_ ? ImGui::GetFrameHeight() + 8 : 0;
  const float inspector_w = std::min(340.0f, display.x * 0.32f);
  const float nodes_h = std::floor(display.y * 0.40f);
  // A new window size lays the panels out again on the edges they belong to.
  const ImGuiCond layout = display.x != last_display_.x || display.y != last_display_.y ? ImGuiCond_Always : ImGuiCond_FirstUseEver;
  last_display_ = display;
  panel_rects_.clear();
  auto record_panel = [&] {
    const ImVec2 p = ImGui::GetWindowPos(), sz = ImGui::GetWindowSize();
    panel_rects_.push_back({p.x, p.y, p.x + sz.x, p.y + sz.y});
  };

  if (show_nodes_) {
    ImGui::SetNextWindowPos({0, display.y - status_h - nodes_h}, layout);
    ImGui::SetNextWindowSize({display.x - (show_inspector_ ? inspector_w : 0), nodes_h}, layout);
    ImGui::SetNextWindowBgAlpha(0.85f);
    ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, {2, 2});
    if (ImGui::Begin("Nodes", &show_nodes_, ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse)) {
      record_panel();
      canvas_.thumbnail = nullptr;
      if (show_previews_)
        canvas_.thumbnail = [this](const std::string& id) { return reinterpret_cast<ImTextureID>(static_cast<intptr_t>(previews_->texture(id))); };
      CanvasResult r = canvas_.draw(*doc_, node_errors_);
      if (!r.message.empty()) set_status(r.message, true);
      if (r.copy) {
        ImGui::SetClipboardText(doc_->copy_selection().c_str());
        set_status("copied " + std::to_string(doc_->selection.size()) + " node(s)", false);
      }
      apply(r.commands, r.merge, r.group_label);
      if (r.seal) doc_->seal();
      if (!injected_throw_.empty()) throw std::runtime_error(std::exchange(injected_throw_, {}));
    }
    ImGui::End();
    ImGui::PopStyleVar();
  }
  if (show_inspector_) {
    ImGui::SetNextWindowPos({display.x - inspector_w, menu_h}, layout);
    ImGui::SetNextWindowSize({inspector_w, display.y - menu_h - status_h}, layout);
    ImGui::SetNextWindowBgAlpha(0.85f);
    if (ImGui::Begin("Inspector", &show_inspector_)) {
      record_panel();
      InspectorResult r = draw_inspector(*doc_);
      doc_->focused_param.clear();  // focused once
      apply(r.commands, r.merge, "");
      if (r.seal) doc_->seal();
      if (doc_->selection.size() == 1)
        if (auto err = node_errors_.find(*doc_->selection.begin()); err != node_errors_.end()) {
          ImGui::Separator();
          ImGui::PushTextWrapPos(0.0f);
          ImGui::TextColored({1.0f, 0.45f, 0.45f, 1.0f}, "%s", err->second.c_str());
          ImGui::PopTextWrapPos();
        }
    }
    ImGui::End();
  }
  if (show_problems_) {
    ImGui::SetNextWindowPos({10, menu_h + 10}, ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize({std::min(560.0f, display.x * 0.5f), std::min(240.0f, display.y * 0.35f)}, ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowBgAlpha(0.9f);
    if (ImGui::Begin("Problems", &show_problems_))
      if (auto target = draw_problems(problems_); target && doc_->graph().find(target->node)) {
        doc_->select_only(target->node);
        doc_->focused_param = target->param;
        show_inspector_ = true;
        set_status("selected " + target->node + (target->param.empty() ? "" : "." + target->param), false);
      }
    ImGui::End();
  }
  if (show_status_) {
    draw_status_line(status_h);
    panel_rects_.push_back({0, display.y - status_h, display.x, display.y});
  }
  draw_popups();

  // Global shortcuts.
  if (!io.WantTextInput) {
    const bool ctrl = io.KeyCtrl, shift = io.KeyShift;
    if (ctrl && ImGui::IsKeyPressed(GLFW_KEY_Z, false)) shift ? redo() : undo();
    if (ctrl && ImGui::IsKeyPressed(GLFW_KEY_Y, false)) redo();
    if (ctrl && ImGui::IsKeyPressed(GLFW_KEY_S, false)) (shift || doc_->path().empty()) ? void(want_save_as_ = true) : save({});
    if (ctrl && ImGui::IsKeyPressed(GLFW_KEY_O, false)) want_open_ = true;
    if (ctrl && ImGui::IsKeyPressed(GLFW_KEY_Q, false)) glfwSetWindowShouldClose(window_, GLFW_TRUE);
    if (ctrl && shift && ImGui::IsKeyPressed(GLFW_KEY_M, false)) show_problems_ = !show_problems_;
    if (ImGui::IsKeyPressed(GLFW_KEY_F12, false)) want_shot_ = true;
  }
}

// While the document has unsaved changes, its current state is written to this process's
// recovery file at most every autosave_seconds; once it is clean again the file goes.
void Viewer::autosave() {
  if (!recovery_) return;
  if (!doc_->dirty()) {
    if (recovery_->written()) recovery_->remove();
    autosaved_revision_ = -1;
    return;
  }
  if (doc_->revision() == autosaved_revision_ || seconds_since(last_autosave_) < options_.autosave_seconds) return;
  last_autosave_ = Clock::now();
  autosaved_revision_ = doc_->revision();
  try {
    recovery_->write(doc_->path(), serialize_graph(doc_->graph()));
  } catch (const std::exception& e) {
    set_status(std::string("autosave failed: ") + e.what(), true);
  }
}

// On start: the newest recovery file a crashed viewer left is offered.
void Viewer::offer_recovery() {
  const fs::path dir = editor::recovery_dir();
  if (dir.empty()) return;
  recovery_.emplace(dir);
  auto orphans = editor::orphaned_recoveries(dir);
  if (orphans.empty()) return;
  offered_recovery_ = std::move(orphans.front());
  want_recovery_prompt_ = true;
}

// The recovered graph replaces the document as one undoable step over the file it belongs to, so
// it is unsaved (Ctrl+S writes it there) and Ctrl+Z shows the file as it was.
void Viewer::recover(const editor::Recovery& r) {
  const std::string name = r.document.empty() ? std::string("untitled") : r.document.string();
  Graph recovered = parse_graph(r.graph_text, name + " (recovered)", library_);
  std::error_code ec;
  if (!r.document.empty() && fs::exists(r.document, ec)) {
    try {
      open_document(load_graph_file(r.document, library_), r.document);
    } catch (const InputError&) {
      open_document(recovered, r.document);  // the file itself broke since: the recovery is all there is
    }
  } else {
    open_document(recovered, r.document);
  }
  on_change(doc_->apply(editor::ReplaceGraph{std::move(recovered), "recover unsaved changes"}));
  fs::remove(r.file, ec);
  last_autosave_ = {};  // this process's own recovery file takes over at once
  set_status("recovered the unsaved changes to " + name + " (Ctrl+S saves them, Ctrl+Z shows the file)", false);
}

void Viewer::draw_recovery_prompt() {
  if (!ImGui::BeginPopupModal("Recover", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
  if (!offered_recovery_) {
    ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
    return;
  }
  const auto& r = *offered_recovery_;
  const std::string name = r.document.empty() ? std::string("an untitled graph") : r.document.filename().string();
  ImGui::Text("Recover unsaved changes to %s from %s?", name.c_str(), editor::describe_time(r.saved_at).c_str());
  if (!r.document.empty()) ImGui::TextDisabled("%s", r.document.string().c_str());
  const bool keys = !ImGui::GetIO().WantTextInput;
  if (ImGui::Button("Recover (Enter)") || (keys && ImGui::IsKeyPressed(GLFW_KEY_ENTER, false))) {
    ImGui::CloseCurrentPopup();
    try {
      recover(r);
    } catch (const InputError& e) {
      set_status("cannot recover: " + (e.diagnostics().empty() ? std::string(e.what()) : e.diagnostics().front().to_string()), true);
    }
    offered_recovery_.reset();
  }
  ImGui::SameLine();
  if (ImGui::Button("Discard (D)") || (keys && ImGui::IsKeyPressed(GLFW_KEY_D, false))) {
    ImGui::CloseCurrentPopup();
    std::error_code ec;
    fs::remove(r.file, ec);
    set_status("discarded the recovered changes", false);
    offered_recovery_.reset();
  }
  ImGui::EndPopup();
}

void Viewer::apply_replay(const editor::ReplayFrame& f) {
  ImGuiIO& io = ImGui::GetIO();
  io.MousePos = {static_cast<float>(f.mouse_x), static_cast<float>(f.mouse_y)};
  for (int i = 0; i < 3; ++i) io.MouseDown[i] = f.buttons[i];
  io.MouseWheel = static_cast<float>(f.wheel);
  std::fill(std::begin(io.KeysDown), std::end(io.KeysDown), false);
  for (const auto& k : f.keys)
    if (int code = glfw_key(k); code >= 0) io.KeysDown[code] = true;
  io.KeyCtrl = f.ctrl;
  io.KeyShift = f.shift;
  io.KeyAlt = io.KeySuper = false;
  if (!f.text.empty()) io.AddInputCharactersUTF8(f.text.c_str());
  if (f.set_clipboard) ImGui::SetClipboardText(f.clipboard.c_str());
  if (!f.throw_message.empty()) injected_throw_ = f.throw_message;
  if (!f.dropped.empty()) dropped_files.push_back(f.dropped);
}

int Viewer::run() {
  library_ = options_.load_library();
  if (!options_.source_node_dir.empty()) watched_dirs_.push_back(options_.source_node_dir);
  watched_dirs_.insert(watched_dirs_.end(), options_.user_node_dirs.begin(), options_.user_node_dirs.end());
  std::vector<editor::ReplayFrame> replay;
  if (!options_.replay.empty()) {
    std::ifstream in(options_.replay);
    if (!in) throw InputError({{options_.replay.string(), 0, 0, "", "", "cannot open the replay file"}});
    std::stringstream text;
    text << in.rdbuf();
    try {
      replay = editor::parse_replay(text.str(), options_.replay.string());
    } catch (const std::invalid_argument& e) {
      throw InputError({{options_.replay.string(), 0, 0, "", "", e.what()}});
    }
  }
  Graph first = load_graph_file(options_.graph_file, library_);  // bad input: exit 2 before a window opens

  if (!glfwInit()) throw std::runtime_error("cannot initialise GLFW (is there a display? try xvfb-run)");
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 5);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  window_ = glfwCreateWindow(options_.width, options_.height, "fxplorer", nullptr, nullptr);
  if (!window_) {
    glfwTerminate();
    throw std::runtime_error("cannot open a window with an OpenGL 4.5 core context");
  }
  glfwMakeContextCurrent(window_);
  glfwSwapInterval(options_.frames > 0 || !replay.empty() ? 0 : 1);
  glfwSetDropCallback(window_, on_drop);

  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // layout comes from the window size, not a file in the cwd
  ImGui::StyleColorsDark();
  fonts_.load(15.0f);
  canvas_.set_fonts(&fonts_);
  ImGui_ImplGlfw_InitForOpenGL(window_, true);
  ImGui_ImplOpenGL3_Init("#version 450 core");

  int code = 0;
  {
    renderer_ = std::make_unique<Renderer>();
    probe_ = std::make_unique<DistanceProbe>();
    progressive_ = std::make_unique<ProgressiveView>(*renderer_, options_.max_samples, options_.moving_scale);
    previews_ = std::make_unique<NodePreviews>();
    shot_size_[0] = options_.shot_width;
    shot_size_[1] = options_.shot_height;
    shot_samples_ = options_.shot_samples;
    if (fs::path dir = config_dir(); !dir.empty()) {
      std::ifstream in(dir / "recent.txt");
      for (std::string line; std::getline(in, line);)
        if (!line.empty()) recent_.push_back(line);
    }
    open_document(std::move(first), options_.graph_file);
    if (!fonts_.message().empty()) set_status(fonts_.message(), false);
    node_stamp_ = node_dirs_stamp(watched_dirs_);
    offer_recovery();

    const int total_frames = options_.frames > 0 ? options_.frames : (replay.empty() ? 0 : static_cast<int>(replay.size()) + 2);
    size_t replay_at = 0;
    // When the current held replay step began (a plain flag + time: GCC 12 misreports an optional here).
    bool holding = false;
    Clock::time_point hold_since{};
    Clock::time_point last = Clock::now();
    long long moving_frames = 0;
    double moving_seconds = 0.0;
    double moving_wall_seconds = 0.0;  // whole frames (events, UI, render, present) while moving
    while (true) {
      glfwPollEvents();
      if (glfwWindowShouldClose(window_)) {
        commit_camera();
        if (doc_->dirty() && total_frames == 0) {
          glfwSetWindowShouldClose(window_, GLFW_FALSE);
          pending_ = Pending::Close;
          want_unsaved_prompt_ = true;
        } else {
          break;
        }
      }
      // The exception boundary: nothing from an edit, a reload, a paste or a menu action ends the
      // viewer; it becomes a status line and the last good graph and image stay.
      auto survive = [&](const std::exception& e) {
        set_status(std::string("internal error (kept the last good state): ") + e.what(), true);
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
      };
      try {
        if (!dropped_files.empty()) request_open(dropped_files.back());  // one document at a time
        dropped_files.clear();
        watch_files();
        autosave();
      } catch (const std::exception& e) {
        survive(e);
      }

      const double dt = seconds_since(last);
      last = Clock::now();
      last_frame_seconds_ = dt;
      ImGui_ImplOpenGL3_NewFrame();
      ImGui_ImplGlfw_NewFrame();
      const editor::ReplayFrame* step = replay_at < replay.size() ? &replay[replay_at] : nullptr;
      if (step) apply_replay(*step);
      ImGui::NewFrame();
      bool moving = false;
      auto t0 = Clock::now();
      try {
        draw_ui();
        draw_screenshot_progress();
        moving = camera_input(dt) || restart_;
        t0 = Clock::now();
        render_fractal(moving);
      } catch (const std::exception& e) {
        ImGui::ErrorCheckEndFrameRecover(nullptr);  // End() the windows and popups the throw left open
        // ...and what was pushed outside any window (the Nodes panel's padding).
        for (ImGuiContext& g = *ImGui::GetCurrentContext(); g.StyleVarStack.Size > 0;) ImGui::PopStyleVar();
        for (ImGuiContext& g = *ImGui::GetCurrentContext(); g.ColorStack.Size > 0;) ImGui::PopStyleColor();
        survive(e);
      }
      ImGui::Render();
      ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
      if (moving) {
        glFinish();
        ++moving_frames;
        moving_seconds += seconds_since(t0);  // render + UI time of moving frames
        moving_wall_seconds += dt;
      }
      if (step && !step->screenshot.empty()) write_window_screenshot(step->screenshot);
      ++frames_;
      if (total_frames > 0 && frames_ >= total_frames && !options_.screenshot.empty()) write_window_screenshot(options_.screenshot);
      glfwSwapBuffers(window_);
      presented_.add(moving ? editor::PresentedFrames::Moving
                            : (shot_ ? editor::PresentedFrames::Screenshot : editor::PresentedFrames::Still),
                     seconds_since(last));

      ++fps_frames_;
      if (double s = seconds_since(fps_start_); s >= 0.5) {
        fps_ = fps_frames_ / s;
        fps_frames_ = 0;
        fps_start_ = Clock::now();
      }
      if (step) {  // a held frame (wait-file, sleep) repeats until its condition is met
        bool hold = false;
        if (!step->wait_for_file.empty() && !fs::exists(step->wait_for_file)) hold = true;
        if (step->sleep_seconds > 0) {
          if (!holding) {
            holding = true;
            hold_since = Clock::now();
          }
          if (seconds_since(hold_since) < step->sleep_seconds) hold = true;
        }
        if (!hold) {
          ++replay_at;
          holding = false;
        }
        if (hold && total_frames > 0) --frames_;
      }
      if (total_frames > 0 && frames_ >= total_frames) break;
      if (options_.until_still && replay_at >= replay.size() && !shot_ && progressive_->still_done()) break;
    }
    if (total_frames > 0) {
      std::cerr << "fxplorer view: " << frames_ << " frames; " << moving_frames << " moving frames at "
                << (moving_seconds > 0 ? moving_frames / moving_seconds : 0.0) << " fps (render + UI; "
                << (moving_wall_seconds > 0 ? moving_frames / moving_wall_seconds : 0.0) << " fps whole frames; target "
                << static_cast<int>(progressive_->target_width() * progressive_->moving_scale()) << "x"
                << static_cast<int>(progressive_->target_height() * progressive_->moving_scale()) << " of "
                << progressive_->target_width() << "x" << progressive_->target_height() << "); "
                << (has_shader_ ? renderer_->gl_renderer() : "") << '\n';
      std::cerr << "fxplorer view: " << progressive_->stats().report(renderer_->accumulation_stats().slowest_draw_seconds)
                << "; " << shot_frames_total_ << " UI frames while screenshot jobs rendered\n";
      std::cerr << "fxplorer view: " << presented_.report() << '\n';
    }
    shot_.reset();
    progressive_.reset();
    previews_.reset();
    if (recovery_) recovery_->remove();  // a clean exit: nothing to recover
    probe_.reset();
    renderer_.reset();
  }
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  glfwDestroyWindow(window_);
  glfwTerminate();
  return code;
}

}  // namespace

int run_viewer(const ViewerOptions& options) {
  Viewer viewer(options);
  return viewer.run();
}

}  // namespace fx::viewer
