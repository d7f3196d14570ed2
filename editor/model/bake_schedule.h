#pragma once
// When the viewer swaps its specialised (baked) program in and out, with no GL: the state
// machine editor/viewer/program_specialiser.* carries out. Params are uniforms while they
// change; once the graph has been still for `still_seconds` (camera moves do not count: the
// baked program keeps the camera a uniform), one bake of the graph as it is starts; a bake that
// finishes while the graph is still as it was is swapped in; any edit goes back to the uniform
// program at once and makes a bake in flight stale (its result is dropped).
#include <map>
#include <optional>
#include <string>

#include "fx/graph.h"
#include "fx/node_library.h"

namespace fx::editor {

inline constexpr double kBakeStillSeconds = 0.4;

// Every enum param of the graph's nodes ("node.param" -> its value, the default where unset).
// The viewer's uniform program (target glsl-live) has them as constants: when these change, it
// is generated again (a combo change, never a drag).
std::map<std::string, Value> enum_choices(const Graph& graph, const NodeLibrary& library);

class BakeSchedule {
 public:
  enum class Program { Uniform, Baked };

  explicit BakeSchedule(double still_seconds = kBakeStillSeconds) : still_seconds_(still_seconds) {}

  // A param, topology or graph change at time `now`: the uniform program from now on. Returns
  // true when the baked one was active (the caller swaps the uniform one back in).
  bool graph_changed(double now);
  // Each frame: the ticket of a bake to start now (the graph has been still long enough, no
  // bake is in flight and the active program is not already this graph's baked one), or none.
  std::optional<long> start(double now);
  // The bake with `ticket` is ready (ok) or failed. Returns true when it is to be swapped in:
  // it is the graph as it still is. A failed bake is not retried until the next edit.
  bool finished(long ticket, bool ok);

  Program active() const { return active_; }
  bool in_flight() const { return in_flight_.has_value(); }
  // The ticket of the graph as it is now (what a bake started now would carry).
  long generation() const { return generation_; }

  // For the viewer's test-mode report.
  struct Counts {
    long started = 0, swapped_in = 0, stale = 0, failed = 0, back_to_uniform = 0;
  };
  const Counts& counts() const { return counts_; }

 private:
  double still_seconds_;
  long generation_ = 0;
  double changed_at_ = 0.0;
  std::optional<long> in_flight_;
  bool failed_ = false;  // the current generation's bake failed
  Program active_ = Program::Uniform;
  Counts counts_;
};

}  // namespace fx::editor
