// SPDX-License-Identifier: MIT
// The viewer's document: open and save, the shader rebuilt on topology changes (keeping the last
// good one on errors), params and camera pushed to the renderer, edits, undo and redo.
#include "viewer/viewer.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <iostream>
#include <stdexcept>

#include "fx/fract_import.h"
#include "fx/glsl_validator.h"
#include "fx/graph_io.h"
#include "fx/graph_validation.h"
#include "fx/group.h"
#include "fx/image_io.h"
#include "model/keyframe_edits.h"
#include "model/library_index.h"
#include "model/new_graph.h"

namespace fx::viewer {

namespace {

// Camera moves less than this apart (wheel notches, key taps) are one undo step.
constexpr double kCameraMergeSeconds = 0.6;

}  // namespace

void Viewer::open_document(Graph graph, const fs::path& path) {
  template_source_.clear();
  doc_ = std::make_unique<editor::EditorDocument>(library_, std::move(graph), path);
  if (previews_) previews_->document_replaced();
  graph_mtime_ = path.empty() ? std::nullopt : mtime(path);
  camera_gesture_ = false;
  file_camera_ = doc_->camera();
  if (file_camera_) camera_.set(file_camera_->position, file_camera_->target, file_camera_->up);
  timeline_.reset();                                     // a hot reload keeps the time: it is an edit, not an open
  show_timeline_ = doc_->graph().animation.has_value();  // View > Timeline shows it for any graph
  problems_.clear("reload");
  problems_.clear("load");
  if (!path.empty()) add_recent(path);
  canvas_.fit_on_next_draw();
  canvas_.group = {};  // a new document opens at its top level
  rebuild();
  update_title();
}

bool Viewer::open_file(const fs::path& path) {
  try {
    Graph g;
    problems_.set("import", {});  // an earlier import's report goes with its graph
    if (looks_like_image_file(path)) {
      auto json = read_embedded_graph(path);
      if (!json) throw std::runtime_error(path.string() + ": the image carries no fxplorer graph");
      g = parse_graph(*json, path.string(), library_);
      open_document(std::move(g), {});
      set_status("opened the graph embedded in " + path.string() + " (Save As to keep it)", false);
    } else if (path.extension() == ".fract") {
      // A Mandelbulber2 scene: imported as `fxplorer import` does, into an untitled graph.
      FractImport imported = import_fract(load_fract_file(path.string()), library_);
      if (auto problems = validate_graph(imported.graph, library_, path.string()); !problems.empty())
        throw InputError(problems);
      open_document(std::move(imported.graph), {});
      std::vector<Diagnostic> report;
      for (const std::string& line : imported.report)
        report.push_back({path.string(), 0, 0, "", "", "not imported: " + line});
      problems_.set("import", report);  // what the graph does not carry, listed until the next open
      set_status("imported " + path.filename().string() + ": " + imported.formula + "; " +
                     std::to_string(imported.report.size()) +
                     " settings not mapped (Problems lists them); Save As keeps it",
                 false);
    } else {
      open_loaded(load_graph_file(path, library_), path);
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

void Viewer::open_loaded(Graph graph, const fs::path& path, bool at_start) {
  if (!editor::is_shipped_graph(path, examples_dir())) {
    open_document(std::move(graph), path);
    if (!at_start) set_status("opened " + path.string(), false);  // the window's first file says nothing
    return;
  }
  open_document(std::move(graph), {});
  template_source_ = path;
  set_status("opened the example " + path.filename().string() + " as a template: Ctrl+S saves a copy", false);
}

void Viewer::request_new() {
  commit_camera();
  if (!doc_->dirty()) return new_document();
  pending_ = Pending::New;
  want_unsaved_prompt_ = true;
}

void Viewer::new_document() {
  open_document(editor::new_graph_template(), {});
  set_status("a new graph: Ctrl+S saves it", false);
}

fs::path Viewer::save_as_suggestion() const {
  if (!doc_->path().empty()) return doc_->path();
  return editor::suggested_save_path(template_source_, editor::user_graphs_dir());
}

void Viewer::update_title() {
  std::string name = !doc_->path().empty()       ? doc_->path().filename().string()
                     : !template_source_.empty() ? template_source_.filename().string() + " (example, read-only)"
                                                 : "untitled";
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
  specialiser_->rebuilding(doc_->graph(), library_, glfwGetTime());  // enums: constants of glsl-live
  const std::string file = doc_->path().string();
  for (const char* source : {"graph", "glslang", "GL driver"}) problems_.clear(source);
  node_errors_ = problems_.by_node();
  auto fail = [&](const char* source, const std::vector<Diagnostic>& ds, const std::string& what) {
    problems_.set(source, ds);
    node_errors_ = problems_.by_node();
    set_status(what + (ds.empty() ? "" : ": " + ds.front().to_string()) +
                   (has_shader_ ? " (showing the last good image)" : ""),
               true);
  };
  auto problems = validate_graph(doc_->graph(), library_, file);
  if (!problems.empty()) return fail("graph", problems, "graph not valid");
  try {
    GeneratedShader shader = generate_shader(doc_->graph(), library_, {Target::GlslLive, false});
    ValidationResult checked = validate_generated(shader);
    if (!checked.ok) return fail("glslang", shader_error_diagnostics(shader, checked, file), "shader does not compile");
    renderer_->set_shader(shader);
    renderer_->pin_program(shader.hash);  // every edit may swap it back: warm programs must not push it out
    set_display_program();
    ++shader_builds_;
    if (timeline_.playing()) ++shader_builds_playing_;  // the timeline test expects none
    shader_ = std::move(shader);
    has_shader_ = true;
    // Its general form, on the worker, for the first edit that moves a fast constant.
    if (!shader_.fast_constants.empty()) specialiser_->make_general(general_uniform_program());
    if (!probe_->set_graph(doc_->graph(), library_))
      std::cerr << "fxplorer view: the distance probe did not build; fly speed follows the target distance\n";
    push_params();
    push_camera();
    if (status_is_error_) set_status("ok", false);
  } catch (const ShaderBuildError& e) {
    fail("GL driver", e.diagnostics(), "the GL driver refused the shader");
  } catch (const InputError& e) {
    fail("graph", e.diagnostics(), "cannot generate the shader");
  }
}

void Viewer::set_display_program() {
  // The resolve's own program (the display transform alone): resolved with the scene's program,
  // llvmpipe runs a masked pass of the whole march for every resolve (docs/PERFORMANCE.md).
  try {
    renderer_->set_display_shader(generate_shader(doc_->graph(), library_, {Target::Display, false}));
  } catch (const std::exception& e) {
    renderer_->set_display_shader({});  // the scene's program resolves, as before
    std::cerr << "fxplorer view: the display program did not build (" << e.what() << "); resolving with the scene's\n";
  }
}

void Viewer::push_params() {
  if (!has_shader_) return;
  if (specialiser_->choices_changed(doc_->graph(), library_)) return rebuild();  // an enum is a constant
  if (const std::string moved = moved_fast_constant(); !moved.empty()) use_general_uniform_program(moved);
  // An edit draws with the uniform program at once (a baked one holds the old values), or with
  // the drag program that has the edited params as uniforms.
  const bool swapped = specialiser_->params_changed(*renderer_, shader_, doc_->graph(), library_, glfwGetTime());
  write_params();
  if (swapped) push_camera();
  push_animation();  // animated params at the timeline's time over their static values
  restart_ = true;
}

std::string Viewer::moved_fast_constant() const {
  return editor::moved_fast_constant(doc_->graph(), library_, shader_.fast_constants);
}

GeneratedShader Viewer::general_uniform_program() const {
  CodegenOptions options{Target::GlslLive, false};
  options.fast_values = false;
  return generate_shader(doc_->graph(), library_, options);
}

// The general program, not the uniform program of the new values: a slider dragged across its
// fast value would otherwise rebuild at each crossing. The next rebuild (a link, an enum) makes
// the fast one again.
void Viewer::use_general_uniform_program(const std::string& moved) {
  try {
    GeneratedShader general = general_uniform_program();
    const bool cached = renderer_->has_program(general.hash);
    // Drawn now only where the uniform program is; else the next swap back to it draws it.
    const bool drawn = specialiser_->active() == editor::BakeSchedule::Program::Uniform;
    if (drawn) renderer_->set_shader(general);
    renderer_->pin_program(general.hash);
    shader_ = std::move(general);
    specialiser_->took_general(moved, cached);
    if (drawn) push_camera();
  } catch (const std::exception& e) {
    // It should not happen (the same graph's program with more uniforms): build afresh.
    std::cerr << "fxplorer view: the general uniform program did not build (" << e.what() << ")\n";
    rebuild();
  }
}

// Every param's value into the program drawn (a specialised one ignores those it baked) and the
// distance probe's.
void Viewer::write_params() {
  const Graph& g = doc_->graph();
  for (const ParamSlot& slot : shader_.params) {
    const Node* node = g.find(slot.node_id);
    const NodeDef* def = node ? node_def_of(*node, library_) : nullptr;  // a code node's own params too
    const ParamDef* p = def ? def->find_param(slot.param) : nullptr;
    if (!p || (slot.node_id == g.output && is_moving_camera_param(slot.param))) continue;  // push_camera's
    auto v = value_components(editor::param_value(*node, *p), p->options);
    try {
      renderer_->set_param(slot.uniform, v);
      probe_->set_param(slot.uniform, v);
    } catch (const std::exception& e) {
      set_status(slot.uniform + ": " + e.what(), true);
    }
  }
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
  auto c = editor::camera_at(doc_->graph(), library_, timeline_.time());  // an animated camera: at this time
  if (!c) c = doc_->camera();
  if (c && change != Change::None && (c->position != camera_.position() || c->target != camera_.target())) {
    camera_.set(c->position, c->target, c->up);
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
  // A move of an animated camera keys it at the current time, as an edit of any animated param does.
  if (editor::camera_at(doc_->graph(), library_, timeline_.time()))
    apply({editor::key_camera(doc_->graph(), library_, timeline_.time(), {camera_.position(), camera_.target()})}, true,
          "");
  else apply({editor::SetCamera{camera_.position(), camera_.target(), camera_.up()}}, true, "");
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

void Viewer::save(const fs::path& path) {
  try {
    commit_camera();
    // The user's graphs folder is ours to make (Save As suggests it for an example's copy).
    if (const fs::path dir = editor::user_graphs_dir(); !path.empty() && !dir.empty() && path.parent_path() == dir) {
      std::error_code ignore;
      fs::create_directories(dir, ignore);
    }
    doc_->save(path, options_.generator);
    template_source_.clear();
    file_camera_ = doc_->camera();
    remove_recovery();
    graph_mtime_ = mtime(doc_->path());
    add_recent(doc_->path());
    set_status("saved " + doc_->path().string(), false);
  } catch (const std::exception& e) {
    set_status(std::string("save failed: ") + e.what(), true);
  }
  update_title();
}

}  // namespace fx::viewer
