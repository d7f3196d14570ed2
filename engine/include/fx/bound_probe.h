// SPDX-License-Identifier: MIT
#pragma once
// The probed scene bound (issue 12): for a graph whose nodes declare no bound (an `iterate`
// chain of fold steps, a code node) and whose render node leaves bound_radius at 0, the field
// is sampled on the GPU on shells about the origin (fx::DistanceProbe) and the sphere it proves
// empty outside is set as the render node's bound on a copy of the graph before it is baked:
// `fxplorer compile --target shadertoy`, `fxplorer render` and frame sequences, bench_scenes.
// The arithmetic and why it is sound: fx/scene_bound.h, engine/src/core/codegen/scene_bound.cpp.
// Needs a GL 4.5 context current (a HeadlessGlContext).
#include <string>

#include "fx/graph.h"
#include "fx/node_library.h"
#include "fx/scene_bound.h"

namespace fx {

struct ProbedBound {
  enum class Kind {
    Explicit,   // the render node's own bound_radius
    Off,        // bound_radius < 0
    Automatic,  // the nodes' declared bound (codegen/bounds.cpp)
    Probed,     // no declared bound: the probe's sphere, `radius` about the origin
    Unbounded,  // no declared bound and the probe refused (`reason`), or probing was turned off
  };
  Kind kind = Kind::Automatic;
  double radius = 0.0;
  int shells = 0;             // probe draws' shells (each ProbeShell's points)
  int points = 0;             // field samples taken in all
  double milliseconds = 0.0;  // the probe's wall time, program build included
  std::string reason;         // why Unbounded: "a plane", "probe off", ...
  // "bound: probed, radius 4.213 (3 shells, 12168 points, 41 ms)" / "bound: automatic" / ...
  std::string line() const;
};

// Probes `graph`'s scene when its source is SceneBoundSource::Unbounded; otherwise says where
// its bound comes from. `probe` false: no probe (Unbounded, reason "probe off").
ProbedBound probe_scene_bound(const Graph& graph, const NodeLibrary& library, bool probe = true);

// probe_scene_bound, and when it probed, the bound set on `graph` (set_scene_bound): pass the
// copy that is about to be baked.
ProbedBound apply_probed_bound(Graph& graph, const NodeLibrary& library, bool probe = true);

}  // namespace fx
