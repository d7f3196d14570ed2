// SPDX-License-Identifier: MIT
#pragma once
// Animated params in the generated shader (docs/animation.md). The Glsl target keeps them as
// uniforms the host sets per frame, even when everything else is baked; the Shadertoy target
// evaluates their tracks from iTime with the same segment table the host uses.
#include <string>

#include "fx/graph.h"
#include "fx/node_library.h"

namespace fx::passes {

// The track animating node.param, nullptr when none does.
const AnimationTrack* animated_track(const Graph& graph, const std::string& node, const std::string& param);

// GLSL ES 3.00-safe lines defining `uniform` as a function of iTime: constant arrays of the
// track's segments (fx_track_<uniform>_t, _v, ...), a function fx_track_<uniform>(t) that
// finds t's segment by binary search and interpolates it, and a macro naming the param after it.
std::string shadertoy_track_glsl(const Animation& animation, const AnimationTrack& track, const ParamDef& param,
                                 const std::string& uniform);

}  // namespace fx::passes
