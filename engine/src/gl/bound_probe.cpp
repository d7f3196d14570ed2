// SPDX-License-Identifier: MIT
// The probed scene bound (fx/bound_probe.h): shells of field samples through the probe target,
// each proving the space between its radius and a smaller one empty (scene_bound.cpp derives
// why), until a shell gains little.
#include "fx/bound_probe.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "fx/distance_probe.h"

namespace fx {

namespace {
// A first shell whose inner radius stays above this share of its own proves nothing useful: the
// field is near everywhere on it (a plane, a repetition).
constexpr double kUseful = 0.9;
// A later shell that gains less than this share ends the descent.
constexpr double kGain = 0.98;
constexpr int kMaxShells = 6;
// Rounds of the slope check per shell: each divides the distances by the slope measured over
// the shell's (new, wider) interval; the fields seen settle in one or two.
constexpr int kSlopeRounds = 4;
}  // namespace

std::string ProbedBound::line() const {
  char text[200];
  switch (kind) {
    case Kind::Explicit: return "bound: the render node's bound_radius";
    case Kind::Off: return "bound: off (bound_radius < 0)";
    case Kind::Automatic: return "bound: automatic (the nodes' declared bounds)";
    case Kind::Probed:
      std::snprintf(text, sizeof text, "bound: probed, radius %.4g (%d shells, %d points, %.0f ms)", radius, shells,
                    points, milliseconds);
      return text;
    case Kind::Unbounded: break;
  }
  return "bound: unbounded (" + reason + ")";
}

ProbedBound probe_scene_bound(const Graph& graph, const NodeLibrary& library, bool probe) {
  ProbedBound out;
  switch (scene_bound_source(graph, library)) {
    case SceneBoundSource::Explicit: out.kind = ProbedBound::Kind::Explicit; return out;
    case SceneBoundSource::Off: out.kind = ProbedBound::Kind::Off; return out;
    case SceneBoundSource::Automatic: out.kind = ProbedBound::Kind::Automatic; return out;
    case SceneBoundSource::Unbounded: break;
  }
  out.kind = ProbedBound::Kind::Unbounded;
  if (!probe) {
    out.reason = "no node declares one; probe off";
    return out;
  }
  const auto start = std::chrono::steady_clock::now();
  const std::optional<double> reach = probe_reach(graph, library, &out.reason);
  if (!reach) return out;
  DistanceProbe field;
  if (!field.set_graph(graph, library)) {
    out.reason = "the probe program did not build";
    return out;
  }
  const auto field_on = [&](double r) {
    std::vector<float> d = field.distances(probe_shell(r).points);
    out.points += static_cast<int>(d.size());
    return d;
  };
  // One shell at `radius`: the radius inside which the surface lies, the field's distances
  // divided by its slope along the radii wherever it falls faster than a distance can.
  const auto descend = [&](double radius) -> std::optional<double> {
    const double theta = probe_shell(radius).covering_angle;
    const std::vector<float> d = field_on(radius);
    if (d.size() != static_cast<size_t>(6 * 26 * 26)) return std::nullopt;
    double scale = 1.0;  // what the distances are divided by
    for (int round = 0; round < kSlopeRounds; ++round) {
      std::vector<float> scaled = d;
      for (float& v : scaled) v = static_cast<float>(v / scale);
      const std::optional<double> inner = shell_inner_radius(radius, theta, scaled);
      if (!inner) return std::nullopt;
      const double mid = 0.5 * (radius + *inner);
      const std::vector<float> at_mid = field_on(mid), at_inner = field_on(*inner);
      const double slope = std::max({radial_slope(radius, d, mid, at_mid), radial_slope(mid, at_mid, *inner, at_inner),
                                     radial_slope(radius, d, *inner, at_inner)});
      if (!std::isfinite(slope)) return std::nullopt;
      // An exact distance has slope 1 along a radius; single precision rounds it either way
      // (shell_inner_radius keeps 1e-4 of the radius in hand for that).
      if (slope <= scale * (1.0 + 1e-3)) return inner;
      scale = slope * 1.01;
    }
    return std::nullopt;
  };
  double radius = *reach;
  for (int shell = 0; shell < kMaxShells; ++shell) {
    const std::optional<double> inner = descend(radius);
    if (!inner || *inner > (shell == 0 ? kUseful : kGain) * radius) {
      if (shell == 0) {
        out.reason =
            "the field proves no shell far out empty: a plane, a repetition, or a field steeper than a distance";
        return out;
      }
      break;
    }
    radius = *inner;
    out.shells = shell + 1;
  }
  out.kind = ProbedBound::Kind::Probed;
  out.radius = radius;
  out.milliseconds = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return out;
}

ProbedBound apply_probed_bound(Graph& graph, const NodeLibrary& library, bool probe) {
  const ProbedBound bound = probe_scene_bound(graph, library, probe);
  if (bound.kind == ProbedBound::Kind::Probed) set_scene_bound(graph, bound.radius);
  return bound;
}

}  // namespace fx
