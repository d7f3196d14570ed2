#pragma once
// The viewer's specialised program (issue 12): while params change the renderer draws the
// uniform program (target glsl: a drag sets uniforms, never recompiles); once the graph has
// been still for a moment (editor/model/bake_schedule.h) the same graph generated for
// glsl-baked (params constants, the camera and animated params still uniforms) is checked by
// glslang and compiled and linked on a worker thread, with a hidden GLFW window's GL context
// that shares objects with the viewer's, and swapped in between two frames. The accumulation
// goes on (same picture: the constants are the uniforms' values), so nothing flashes. An edit
// swaps the uniform program back at once and makes a bake in flight stale.
#include <condition_variable>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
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
  ProgramSpecialiser(GLFWwindow* share, bool enabled, bool log);
  ~ProgramSpecialiser();  // joins the worker; the renderer's context must still be alive
  ProgramSpecialiser(const ProgramSpecialiser&) = delete;
  ProgramSpecialiser& operator=(const ProgramSpecialiser&) = delete;

  // A param or topology edit (the caller has the uniform program's shader as `uniform`):
  // the renderer draws the uniform program again. Returns true when it swapped (the caller
  // writes the params and the camera again: set_shader reset them to the table's).
  bool graph_changed(Renderer& renderer, const GeneratedShader& uniform, double now);
  // Each frame, before drawing: starts a bake of `graph` once it is still, swaps a finished one
  // in. Returns true when the baked program became the renderer's (write the live camera).
  bool frame(Renderer& renderer, const Graph& graph, const NodeLibrary& library, double now);

  // The uniform program's enum constants (target glsl-live): remembered at each rebuild; when
  // they differ, a param edit is a rebuild.
  void remember_choices(const Graph& graph, const NodeLibrary& library) {
    choices_ = editor::enum_choices(graph, library);
  }
  bool choices_changed(const Graph& graph, const NodeLibrary& library) const {
    return editor::enum_choices(graph, library) != choices_;
  }

  editor::BakeSchedule::Program active() const { return schedule_.active(); }
  const char* active_name() const;
  // Counts for the test-mode report: swaps, stale and failed bakes, frames drawn with a baked
  // program whose values the graph no longer has (always 0 unless the swap back broke), the
  // slowest swap on the UI thread, the worker's glslang and compile times.
  std::string report(const Renderer& renderer) const;

 private:
  struct Job {
    long ticket = 0;
    GeneratedShader shader;
  };
  struct Result {
    long ticket = 0;
    GeneratedShader shader;
    PreparedProgram program;
    std::string error;
    double validate_seconds = 0.0, compile_seconds = 0.0;
  };
  void work();

  bool log_;
  GLFWwindow* context_ = nullptr;
  editor::BakeSchedule schedule_;
  // Every node's params when the bake in flight started, and those of the baked program drawn.
  std::vector<std::map<std::string, Value>> pending_params_, baked_params_;
  std::map<std::string, Value> choices_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::optional<Job> job_;
  std::optional<Result> result_;
  bool quit_ = false;
  std::thread worker_;

  long stale_frames_ = 0;
  double swapped_at_ = -1.0, slowest_first_frame_seconds_ = 0.0;  // the frame of a swap, timed
  double slowest_swap_seconds_ = 0.0, slowest_validate_seconds_ = 0.0, slowest_compile_seconds_ = 0.0;
};

}  // namespace fx::viewer
