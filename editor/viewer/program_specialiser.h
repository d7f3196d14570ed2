// SPDX-License-Identifier: MIT
#pragma once
// The viewer's specialised programs (issue 12): after an edit the renderer draws the uniform
// program (target glsl-live: a drag sets uniforms, never recompiles); during a drag, a program
// baked but for the dragged params (glsl-baked with CodegenOptions::live_params); once the graph
// has been still for a moment the same graph generated for glsl-baked (params constants, the
// camera and animated params still uniforms). editor/model/bake_schedule.h decides which and
// when. Each is checked by glslang and compiled and linked on a worker thread, with a hidden
// GLFW window's GL context that shares objects with the viewer's, and swapped in between two
// frames; one the renderer's program cache still holds (a second drag of the same param, the
// others unchanged, or a bake of values baked before) is swapped in at once without the worker.
// The accumulation goes on (same picture: the constants are the uniforms' values), so nothing
// flashes. An edit the active program cannot take swaps the uniform program back at once and
// makes a program in flight stale.
#include <chrono>
#include <condition_variable>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "fx/codegen.h"
#include "fx/graph.h"
#include "fx/node_library.h"
#include "fx/renderer.h"
#include "model/bake_schedule.h"

struct GLFWwindow;

namespace fx::viewer {

class ProgramSpecialiser {
 public:
  // Makes the worker's context (a hidden window sharing `share`'s objects); call on the thread
  // that owns `share`, with its context current. `enabled` false: never bakes (--no-bake).
  // `log`: each swap on stderr (test mode).
  // `warm` false: no warm drag programs (--no-warm).
  ProgramSpecialiser(GLFWwindow* share, bool enabled, bool log, bool warm = true);
  ~ProgramSpecialiser();  // joins the worker; the renderer's context must still be alive
  ProgramSpecialiser(const ProgramSpecialiser&) = delete;
  ProgramSpecialiser& operator=(const ProgramSpecialiser&) = delete;

  // A param edit (the caller has the uniform program's shader as `uniform`, `graph` as edited):
  // the renderer draws the uniform program again unless the active drag program has the edited
  // params as uniforms, or the edit (no drag: an undo, a click, a rebuild's) is back to values
  // whose baked program the cache holds (take_cached_bake). Returns true when it swapped (the
  // caller writes the params and the camera again: set_shader reset them to the table's).
  // A warm drag program of the edited params (made before the drag, kept in the renderer's
  // cache) is swapped in instead of the uniform one, with no compile.
  bool params_changed(Renderer& renderer, const GeneratedShader& uniform, const Graph& graph,
                      const NodeLibrary& library, double now);
  // After an edit that is no drag (an undo or redo, a rebuild, a click) while no baked program is
  // drawn: when the renderer's cache still holds the baked program of the graph's values now
  // (they were baked before), it is swapped in at once, with no worker and no wait for the graph
  // to be still. Returns true when it swapped (the caller writes the params and the camera).
  bool take_cached_bake(Renderer& renderer, const Graph& graph, const NodeLibrary& library);
  // The params the user may drag next (the selected node's: editor::drag_hints): their drag
  // programs are made once the graph is still and baked. Cheap when the selection is the same.
  void set_selection(const Graph& graph, const NodeLibrary& library, const std::set<std::string>& selection);
  // Each frame, before drawing: starts a drag program or a bake of `graph` when the schedule
  // says, swaps a finished one in. Returns true when a specialised program became the
  // renderer's (write the params, the live camera and the animated params: it starts at its
  // table's values).
  bool frame(Renderer& renderer, const Graph& graph, const NodeLibrary& library, double now);

  // A rebuild of the uniform program (topology, an enum, a reload) is starting: every
  // specialised program is of another graph; the uniform program's enum constants (target
  // glsl-live) are remembered (when they differ, a param edit is a rebuild).
  void rebuilding(const Graph& graph, const NodeLibrary& library, double now) {
    schedule_.graph_changed(now, editor::program_values(graph));
    selection_.reset();  // the warm hints again from the new graph (set_selection)
    ++rebuilds_;         // a warm enum program in flight is of the old graph
    general_.reset();    // the rebuild says again (make_general)
    active_name_ = "uniform";
    remember_choices(graph, library);
  }
  // The uniform program's enum constants (target glsl-live): remembered at each rebuild; when
  // they differ, a param edit is a rebuild.
  void remember_choices(const Graph& graph, const NodeLibrary& library) {
    choices_ = editor::enum_choices(graph, library);
  }
  bool choices_changed(const Graph& graph, const NodeLibrary& library) const {
    return editor::enum_choices(graph, library) != choices_;
  }

  // The rebuild's uniform program has fast constants (GeneratedShader::fast_constants): its
  // general form (every param but enums a uniform, what an edit that moves one of them off its
  // fast value draws, Viewer::use_general_uniform_program) is made on the worker as soon as it is
  // free, before the bake, and left in the renderer's cache (one drag later finds it there
  // instead of compiling on the UI thread).
  void make_general(GeneratedShader general) {
    general_ = std::move(general);
    general_rebuild_ = rebuilds_;
  }
  // An edit moved a fast constant: the viewer's uniform program is the general one from now on
  // (`cached`: the renderer's cache held it). For the log and the report.
  void took_general(const std::string& moved, bool cached);

  editor::BakeSchedule::Program active() const { return schedule_.active(); }
  // "uniform", "drag: bulb.power" or "baked", for the status line.
  const char* active_name() const { return active_name_.c_str(); }
  // Counts for the test-mode report: swaps, stale and failed programs, drag programs started,
  // swapped in and reused from the renderer's cache, frames drawn with a specialised program
  // whose values the graph no longer has (always 0 unless the swap back broke), the slowest
  // swap on the UI thread, the worker's glslang and compile times (bakes and drag programs).
  std::string report(const Renderer& renderer) const;

 private:
  struct Job {
    long ticket = 0;
    GeneratedShader shader;
    bool warm = false;
    bool general = false;  // the general uniform program (make_general)
  };
  struct Result {
    long ticket = 0;
    GeneratedShader shader;
    PreparedProgram program;
    std::string error;
    double validate_seconds = 0.0, compile_seconds = 0.0;
    bool warm = false, general = false;
  };
  void work();
  // The worker's next job, replacing one it has not taken yet (a warm enum job so replaced is
  // dropped until the next selection or rebuild).
  void post(Job job);
  // Worker jobs of the warm enum programs have negative tickets (the schedule's are positive).
  void start_enum_warming(Renderer& renderer, const Graph& graph, const NodeLibrary& library, double now);
  // The schedule's verdict on a finished program: swapped in (`program`, or the renderer's
  // cached one when empty) or not.
  bool swap_in(Renderer& renderer, long ticket, GeneratedShader shader, PreparedProgram program,
               const std::string& how);

  bool log_, warm_;
  GLFWwindow* context_ = nullptr;
  editor::BakeSchedule schedule_;
  // What the program in flight was generated from (its ticket and uniforms), and the active one.
  struct Made {
    editor::ProgramValues values;
    std::set<std::string> live;
  };
  Made pending_, active_made_;
  // A specialised program became the renderer's at `t0`: what it was made from, its name for the
  // status line, the slowest swap, the frame to time, the test-mode line ("program: NAME (HOW,
  // swap .. ms)").
  void note_swap(Made made, const std::string& how, std::chrono::steady_clock::time_point t0);
  std::string active_name_ = "uniform";
  std::map<std::string, Value> choices_;
  std::optional<std::set<std::string>> selection_;  // what the warm hints were made for
  std::vector<editor::EnumHint> enum_hints_;        // the selected node's other combo options
  size_t enum_next_ = 0;                            // the next of them to make
  long rebuilds_ = 0, enum_ticket_ = 0, enum_rebuild_ = 0;
  bool enum_in_flight_ = false;
  std::string enum_name_;  // "sun.shadows = soft", for the log
  long enum_kept_ = 0;
  std::optional<GeneratedShader> general_;  // to make when the worker is free
  long general_rebuild_ = 0;                // the rebuild it is of
  bool general_in_flight_ = false;
  long general_kept_ = 0, general_taken_ = 0, general_compiled_ = 0;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::optional<Job> job_;
  std::optional<Result> result_;
  bool quit_ = false;
  std::thread worker_;

  long stale_frames_ = 0, drag_reused_ = 0, drag_frames_ = 0, warm_swaps_ = 0;
  std::chrono::steady_clock::time_point swapped_at_{};  // the frame of a swap, timed
  bool swap_drawn_next_ = true;                         // false: swapped_at_ is this frame's (a warm swap at an edit)
  double slowest_first_frame_seconds_ = 0.0;
  double slowest_swap_seconds_ = 0.0, slowest_validate_seconds_ = 0.0, slowest_compile_seconds_ = 0.0;
};

}  // namespace fx::viewer
