// SPDX-License-Identifier: MIT
#pragma once
// Keyframe edits for the viewer's timeline and inspector (docs/viewer.md, "Timeline"): set or
// replace a key, delete one, move one in time, key the camera, change the duration, fps or loop.
// Each builds a SetAnimation command (the graph's whole animation section after the edit), so
// the document applies it as one undoable step and refuses it when fx validation would object.
// No GL: the tests drive these directly.
#include <optional>
#include <string>
#include <vector>

#include "fx/animation.h"
#include "fx/graph.h"
#include "fx/node_library.h"
#include "model/editor_document.h"

namespace fx::editor {

// The animation section a graph's first key creates: 4 s at 30 fps, or long enough for the key.
constexpr double kDefaultDuration = 4.0;
constexpr double kDefaultFps = 30.0;

// The track of node.param, nullptr when the param is not animated.
const AnimationTrack* find_track(const Graph& graph, const std::string& node, const std::string& param);
// The key of `track` at `seconds`: within half a frame (a key is "at" the frame that shows it).
std::optional<size_t> key_at(const AnimationTrack& track, double seconds, double fps);
// The time a timeline shows for the graph (its animation's or, before the first key, the defaults).
Animation timing_of(const Graph& graph);

// The value node.param shows at `seconds`: its track's when animated, else the node's value.
Value value_at(const Graph& graph, const Node& node, const ParamDef& def, double seconds);
// The view the render node's tracks give at `seconds`; nullopt when neither camera param is
// animated (the document's camera is the view).
std::optional<SetCamera> camera_at(const Graph& graph, const NodeLibrary& library, double seconds);

// Sets or replaces the key of node.param at `seconds` (a key within half a frame is replaced, its
// time and interpolation kept), creating the track and the animation section when needed; the
// duration grows to cover the key. `value`: the param's value at that time when left out.
// Throws std::invalid_argument (unknown node or param, a param that cannot be animated).
SetAnimation set_key(const Graph& graph, const NodeLibrary& library, const std::string& node, const std::string& param,
                     double seconds, std::optional<Value> value = std::nullopt);
// Removes key `index` of node.param's track; the track goes with its last key.
SetAnimation delete_key(const Graph& graph, const std::string& node, const std::string& param, size_t index);
// Moves key `index` to `seconds` (clamped to the animation): refused when it would land on or
// pass another key of the track (keys keep their order).
SetAnimation move_key(const Graph& graph, const std::string& node, const std::string& param, size_t index,
                      double seconds);
// One key of one track, as the timeline selects them: all of a node's keys at one time.
struct KeyRef {
  std::string node, param;
  size_t index = 0;
  bool operator==(const KeyRef&) const = default;
};
// The keys of `node`'s tracks within half a frame of `seconds`.
std::vector<KeyRef> keys_at(const Graph& graph, const std::string& node, double seconds);
// Several keys moved to `seconds` or deleted as one step (the timeline's column of a node's keys).
SetAnimation move_keys(const Graph& graph, const std::vector<KeyRef>& keys, double seconds);
SetAnimation delete_keys(const Graph& graph, const std::vector<KeyRef>& keys);
// Keys camera_position and camera_target (from `view`) and fov (its value at that time) of the
// render node at `seconds`, as one step.
SetAnimation key_camera(const Graph& graph, const NodeLibrary& library, double seconds, const SetCamera& view);
// Duration, frames per second and loop; refused (by validation) when a key would fall outside.
SetAnimation set_timing(const Graph& graph, double duration, double fps, bool loop);
// The interpolation of the segment leaving key `index`.
SetAnimation set_interpolation(const Graph& graph, const std::string& node, const std::string& param, size_t index,
                               Interpolation interpolation);

// What EditorDocument::apply does with a SetAnimation: the new section replaces the old one unless
// fx validation finds a problem in it the graph did not have (std::invalid_argument, the message).
Change apply_animation(Graph& graph, const NodeLibrary& library, const SetAnimation& edit);

}  // namespace fx::editor
