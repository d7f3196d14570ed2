// SPDX-License-Identifier: MIT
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
// - warm drag programs: once the baked program is in, the drag programs of the params the user
//   is likely to drag next (the selected node's sliders: drag_hints) are made one by one and kept
//   in the renderer's cache, so the first edit of such a param swaps its drag program in at once
//   instead of drawing the uniform program while the worker compiles it.
// A program finished while the graph still differs from it only in its uniforms is swapped in;
// an edit outside the active program's uniforms goes back to the uniform program at once; a
// program in flight that the graph has left is stale (its result is dropped).
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "fx/codegen.h"
#include "fx/graph.h"
#include "fx/node_library.h"

namespace fx::editor {

inline constexpr double kBakeStillSeconds = 0.4;

// Every enum param of the graph's nodes ("node.param" -> its value, the default where unset).
// The viewer's uniform program (target glsl-live) has them as constants: when these change, it
// is generated again (a combo change, never a drag).
std::map<std::string, Value> enum_choices(const Graph& graph, const NodeLibrary& library);

// The first of a uniform program's fast constants (GeneratedShader::fast_constants) that the
// graph no longer has: its value moved, or a track animates it now (the host would set a uniform
// the program does not have). "node.param", or "" while every one holds. An inner param of a
// group that the group does not expose is not the graph's to move (an edit inside a group is a
// rebuild).
std::string moved_fast_constant(const Graph& graph, const NodeLibrary& library,
                                const std::vector<ParamSlot>& fast_constants);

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
// The drag programs worth warming for `selection`: one set per param its inspector shows as a
// slider or drag of the one selected node (float, int, vec and colour params; not enums, bools,
// params a link drives, or the output node's camera), in the inspector's order, at most `max`.
std::vector<std::set<std::string>> drag_hints(const Graph& graph, const NodeLibrary& library,
                                              const std::set<std::string>& selection, size_t max);
inline constexpr size_t kMaxWarmPrograms = 6;

// A combo of the selected node set to another option: the uniform program of that graph (target
// glsl-live has enums as constants) is made while still, so choosing it compiles nothing.
struct EnumHint {
  std::string node, param;
  Value option;
};
// The selected node's enum params (those no link drives), each option but the current one, in
// the inspector's order, at most `max`.
std::vector<EnumHint> enum_hints(const Graph& graph, const NodeLibrary& library, const std::set<std::string>& selection,
                                 size_t max);
inline constexpr size_t kMaxWarmEnumPrograms = 6;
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
    bool warm = false;  // a warm drag program: into the cache (warm_finished), not drawn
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
  // A warm program is ready (ok) or failed. Returns true when it is to be kept in the cache (it
  // is still of this topology and these values); a failure ends warming until the next
  // topology change, as a failed drag program does.
  bool warm_finished(long ticket, bool ok);

  // The drag programs to warm from now on (drag_hints); those made already stay usable.
  void set_warm_hints(std::vector<std::set<std::string>> hints) { hints_ = std::move(hints); }
  // After params_changed: whether a warm program serves a drag of exactly `live` now (made for
  // this topology, and the graph differs from it only in `live`); take_warm makes it the active
  // drag program (the caller swaps it in from the renderer's cache).
  bool has_warm(const std::set<std::string>& live) const;
  void take_warm(const std::set<std::string>& live);
  // Whether the last params_changed continued a drag (the same params again soon after): no
  // edit to look for a cached baked program at (its values were never still).
  bool dragging() const { return dragging_; }
  // The renderer's cache still holds the baked program of the graph's values now (an undo or a
  // redo back to values that were baked before, a click back to them): it is the active program
  // from now on, with nothing to bake; a bake in flight is stale.
  void take_cached_bake();

  Program active() const { return active_; }
  // The active program's uniforms besides the camera and animated params (Drag), else empty.
  const std::set<std::string>& active_live() const { return active_spec_.live; }
  bool in_flight() const { return in_flight_.has_value(); }
  // Nothing left to make: still, the baked program in (or failed), every warm hint served (or
  // warming failed). The worker is free for other programs (the viewer's warm enum programs).
  bool settled(double now) const;
  // The params the last edit changed (params_changed), if it changed params only.
  const std::optional<std::set<std::string>>& last_edit() const { return last_edit_; }

  // For the viewer's test-mode report. started / swapped_in count both kinds; drag_* the drag
  // programs among them.
  struct Counts {
    long started = 0, swapped_in = 0, stale = 0, failed = 0, back_to_uniform = 0;
    long drag_started = 0, drag_swapped_in = 0;
    long warm_started = 0, warm_kept = 0, warm_taken = 0;
    long cached_bakes = 0;  // take_cached_bake
  };
  const Counts& counts() const { return counts_; }

 private:
  struct Spec {
    long ticket = 0;
    long generation = 0;  // of the topology it was made for
    std::set<std::string> live;
    ProgramValues values;
    bool warm = false;
  };
  // The graph differs from the program only in its uniforms.
  bool serves(const Spec& spec) const;
  Spec request(std::set<std::string> live);
  // The warm program kept for `live` that serves now, or null.
  const Spec* warm_for(const std::set<std::string>& live) const;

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
  bool dragging_ = false;  // the last edit continued a drag
  Program active_ = Program::Uniform;
  Spec active_spec_;
  std::vector<std::set<std::string>> hints_;
  std::vector<Spec> warm_;  // warm programs kept (the renderer's cache may have let some go)
  Counts counts_;
};

}  // namespace fx::editor
