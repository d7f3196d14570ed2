// SPDX-License-Identifier: MIT
#pragma once
// Keyframe animation of node params (docs/animation.md): the model, its evaluation on the host,
// and the checks of a graph's tracks. JSON and numbers only: no GL, so the CLI, the viewer and
// the code generator (which writes the same curves as GLSL) share one definition.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "fx/value.h"

namespace fx {

// How a segment leaves the key that starts it (the last key's interpolation is not used).
enum class Interpolation {
  Step,  // hold the key's value until the next key
  Linear,
  Smooth,  // monotone cubic (Fritsch-Carlson): no overshoot between keys, no flattening at keys
  Ease,    // ease in/out: the value rests at both keys (3s^2 - 2s^3)
};

std::string_view interpolation_name(Interpolation i);
std::optional<Interpolation> interpolation_from_name(std::string_view name);

struct AnimationKey {
  double time = 0.0;  // seconds
  Value value;        // of the param's type
  Interpolation interpolation = Interpolation::Linear;
};

// One param of one node, "bulb.power" in the file.
struct AnimationTrack {
  std::string node;
  std::string param;
  std::vector<AnimationKey> keys;  // strictly increasing times
};

struct Animation {
  double duration = 10.0;  // seconds
  double fps = 30.0;
  bool loop = false;  // time wraps at duration (playing, and frames past the end)
  std::vector<AnimationTrack> tracks;

  const AnimationTrack* find(std::string_view node, std::string_view param) const;
  AnimationTrack* find(std::string_view node, std::string_view param);
  // round(duration * fps), at least 1.
  int frame_count() const;
  // The seconds frame `frame` shows: frame / fps, wrapped at duration when looping.
  double frame_time(long long frame) const;
  double wrap_time(double seconds) const;
};

// Numbers and vectors can be animated (float, int, vec2, vec3, vec4, colour); bool and enum
// params are discrete choices and cannot.
bool is_animatable(ParamType type);

// One segment of a track as the generator writes it in GLSL: on [t0, t1) the value is
// hermite(v0, v1, m0, m1, s) of s = (t - t0) / (t1 - t0), m scaled by (t1 - t0), per component;
// Step holds v0, Linear, Ease and Smooth are the same cubic with other tangents (Ease: 0,
// Linear: the secant). Host and GLSL evaluate exactly this table, so they agree.
struct TrackSegment {
  double t0 = 0.0, t1 = 0.0;
  Interpolation interpolation = Interpolation::Linear;
  std::vector<double> v0, v1, m0, m1;  // m: tangents times (t1 - t0)
};
std::vector<TrackSegment> track_segments(const AnimationTrack& track);

// The track's value at `seconds` (not wrapped: pass Animation::wrap_time), as components;
// before the first key the first value, after the last the last. Int params are rounded
// (floor(x + 0.5), as the GLSL does).
std::vector<double> evaluate_track(const AnimationTrack& track, ParamType type, double seconds);
// The same through precomputed segments (what a per-frame loop uses).
std::vector<double> evaluate_segments(const std::vector<TrackSegment>& segments, ParamType type, double seconds);

}  // namespace fx
