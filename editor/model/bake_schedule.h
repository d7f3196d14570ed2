#pragma once
// When the viewer swaps its specialised programs in and out, with no GL: the state machine
// editor/viewer/program_specialiser.* carries out. Three programs draw the graph:
// - the uniform program (target glsl-live): every param a uniform, drawn after any edit;
// - a drag program (glsl-baked with the dragged params left uniforms, CodegenOptions::live_params):
//   when the same params change in two edits in a row (a drag: a slider moves every frame, a
//   click moves it once), a program baked but for them is compiled at once and swapped in while
//   the edits stay inside that set (their values go in as uniforms);
// - the baked program (glsl-baked): once the graph has been still for `still_seconds` (camera
//   moves do not count: every program keeps the camera a uniform).
// A program finished while the graph still differs from it only in its uniforms is swapped in;
// an edit outside the active program's uniforms goes back to the uniform program at once; a
// program in flight that the graph has left is stale (its result is dropped).
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "fx/graph.h"
#include "fx/node_library.h"

namespace fx::editor {

inline constexpr double kBakeStillSeconds = 0.4;

// Every enum param of the graph's nodes ("node.param" -> its value, the default where unset).
// The viewer's uniform program (target glsl-live) has them as constants: when these change, it
// is generated again (a combo change, never a drag).
std::map<std::string, Value> enum_choices(const Graph& graph, const NodeLibrary& library);

// What a specialised program is generated from, besides the topology (a topology change
// rebuilds everything): every param value the graph sets ("node.param"; the output node's
// camera_* left out, a uniform in every program), the animated params (uniforms in every
// program, so a track added or removed changes the source), and each node's group and code
// definition (shared and never changed in place: an edit inside a group makes a new one).
struct ProgramValues {
  std::map<std::string, Value> params;
  std::set<std::string> animated;
  std::vector<const void*> definitions;
  bool operator==(const ProgramValues&) const = default;
};
ProgramValues program_values(const Graph& graph);
// The "node.param"s whose values differ (set, changed or reset), or none when more than values
// differ (nodes, animated params, definitions).
std::optional<std::set<std::string>> changed_params(const ProgramValues& before, const ProgramValues& after);

class BakeSchedule {
 public:
  enum class Program { Uniform, Drag, Baked };
  // A program to generate and compile: everything baked but `live` ("node.param"; none: the
  // baked program).
  struct Request {
    long ticket = 0;
    std::set<std::string> live;
  };

  explicit BakeSchedule(double still_seconds = kBakeStillSeconds) : still_seconds_(still_seconds) {}

  // A topology or graph change at time `now` (values: the graph's after it): the uniform
  // program from now on, every program in flight stale. Returns true when a specialised one was
  // active (the caller swaps the uniform one back in).
  bool graph_changed(double now, ProgramValues values = {});
  // A param edit: the uniform program again unless the active one has the changed params as
  // uniforms (the caller then sets them); a change beyond values is graph_changed. Returns true
  // when the active program has to go back to the uniform one.
  bool params_changed(double now, ProgramValues values);
  // Each frame: the program to start now (still long enough: the baked one; in a drag: a drag
  // program for the dragged set), or none (one in flight, the active one already serves, one
  // failed for this graph).
  std::optional<Request> start(double now);
  // The program with `ticket` is ready (ok) or failed. Returns true when it is to be swapped in:
  // the graph differs from it only in its uniforms. A failed bake is not retried until the next
  // edit, a failed drag program until the next topology change.
  bool finished(long ticket, bool ok);

  Program active() const { return active_; }
  // The active program's uniforms besides the camera and animated params (Drag), else empty.
  const std::set<std::string>& active_live() const { return active_spec_.live; }
  bool in_flight() const { return in_flight_.has_value(); }

  // For the viewer's test-mode report. started / swapped_in count both kinds; drag_* the drag
  // programs among them.
  struct Counts {
    long started = 0, swapped_in = 0, stale = 0, failed = 0, back_to_uniform = 0;
    long drag_started = 0, drag_swapped_in = 0;
  };
  const Counts& counts() const { return counts_; }

 private:
  struct Spec {
    long ticket = 0;
    long generation = 0;  // of the topology it was made for
    std::set<std::string> live;
    ProgramValues values;
  };
  // The graph differs from the program only in its uniforms.
  bool serves(const Spec& spec) const;
  Spec request(std::set<std::string> live);

  double still_seconds_;
  long generation_ = 0, next_ticket_ = 0;
  double changed_at_ = 0.0;
  ProgramValues values_;  // the graph's now
  std::optional<Spec> in_flight_;
  bool failed_ = false;       // the baked program of the current values failed
  bool drag_failed_ = false;  // a drag program of the current topology failed
  // The params the last edit changed and when: the same set again soon after is a drag.
  std::optional<std::set<std::string>> last_edit_, drag_wanted_;
  double last_edit_at_ = -1e9;
  Program active_ = Program::Uniform;
  Spec active_spec_;
  Counts counts_;
};

}  // namespace fx::editor
