// SPDX-License-Identifier: MIT
// Keyframe edits: each builds the animation section after the edit; apply_animation checks it with
// the engine's validation, so the editor refuses exactly what the loader would refuse.
#include "model/keyframe_edits.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <stdexcept>

#include "fx/graph_validation.h"

namespace fx::editor {

namespace {

[[noreturn]] void refuse(const std::string& message) { throw std::invalid_argument(message); }

std::string seconds_label(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g s", s);
  return buf;
}

Value to_value(const std::vector<double>& c, ParamType type) {
  if (type == ParamType::Float || type == ParamType::Int) return c.empty() ? 0.0 : c[0];
  return c;
}

AnimationTrack& track_or_throw(Animation& a, const std::string& node, const std::string& param, size_t index) {
  AnimationTrack* t = a.find(node, param);
  if (!t) refuse(node + "." + param + " is not animated");
  if (index >= t->keys.size()) refuse(node + "." + param + " has no key " + std::to_string(index));
  return *t;
}

const ParamDef& animatable_param(const Graph& graph, const NodeLibrary& library, const std::string& node,
                                 const std::string& param, const Node*& out) {
  out = graph.find(node);
  if (!out) refuse("no node '" + node + "'");
  const NodeDef* def = library.find(out->type);
  const ParamDef* p = def ? def->find_param(param) : nullptr;
  if (!p) refuse("node '" + node + "' has no param '" + param + "'");
  if (!is_animatable(p->type))
    refuse("param " + node + "." + param + " is " + std::string(param_type_name(p->type)) + " and cannot be animated");
  return *p;
}

}  // namespace

const AnimationTrack* find_track(const Graph& graph, const std::string& node, const std::string& param) {
  return graph.animation ? graph.animation->find(node, param) : nullptr;
}

std::optional<size_t> key_at(const AnimationTrack& track, double seconds, double fps) {
  const double half_frame = 0.5 / std::max(fps, 1e-6);
  for (size_t k = 0; k < track.keys.size(); ++k)
    if (std::abs(track.keys[k].time - seconds) < half_frame) return k;
  return std::nullopt;
}

Animation timing_of(const Graph& graph) {
  if (graph.animation) return *graph.animation;
  Animation a;
  a.duration = kDefaultDuration;
  a.fps = kDefaultFps;
  return a;
}

Value value_at(const Graph& graph, const Node& node, const ParamDef& def, double seconds) {
  if (const AnimationTrack* t = find_track(graph, node.id, def.name); t && !t->keys.empty())
    return to_value(evaluate_track(*t, def.type, seconds), def.type);
  return param_value(node, def);
}

std::optional<SetCamera> camera_at(const Graph& graph, const NodeLibrary& library, double seconds) {
  auto camera = graph_camera(graph, library);
  const Node* render = graph.find(graph.output);
  const NodeDef* def = render ? library.find(render->type) : nullptr;
  if (!camera || !def) return std::nullopt;
  bool animated = false;
  auto fill = [&](const char* name, std::array<double, 3>& out) {
    const AnimationTrack* t = find_track(graph, render->id, name);
    const ParamDef* p = def->find_param(name);
    if (!t || t->keys.empty() || !p) return;
    auto v = evaluate_track(*t, p->type, seconds);
    for (size_t i = 0; i < 3 && i < v.size(); ++i) out[i] = v[i];
    animated = true;
  };
  fill("camera_position", camera->position);
  fill("camera_target", camera->target);
  if (!animated) return std::nullopt;
  return camera;
}

SetAnimation set_key(const Graph& graph, const NodeLibrary& library, const std::string& node, const std::string& param,
                     double seconds, std::optional<Value> value) {
  const Node* n = nullptr;
  const ParamDef& def = animatable_param(graph, library, node, param, n);
  if (!std::isfinite(seconds) || seconds < 0.0) refuse("a key's time is 0 s or later");
  Animation a = timing_of(graph);
  a.duration = std::max(a.duration, seconds);
  if (!value) value = value_at(graph, *n, def, seconds);
  AnimationTrack* track = a.find(node, param);
  if (!track) track = &a.tracks.emplace_back(AnimationTrack{node, param, {}});
  double at = seconds;
  if (auto k = key_at(*track, seconds, a.fps)) {
    track->keys[*k].value = *value;
    at = track->keys[*k].time;
  } else {
    auto it = std::find_if(track->keys.begin(), track->keys.end(),
                           [&](const AnimationKey& key) { return key.time > seconds; });
    track->keys.insert(it, AnimationKey{seconds, *value, Interpolation::Smooth});
  }
  return {std::move(a), "key " + node + "." + param + " at " + seconds_label(at),
          "key:" + node + "." + param + "@" + std::to_string(at)};
}

SetAnimation delete_key(const Graph& graph, const std::string& node, const std::string& param, size_t index) {
  Animation a = timing_of(graph);
  AnimationTrack& t = track_or_throw(a, node, param, index);
  const double at = t.keys[index].time;
  t.keys.erase(t.keys.begin() + static_cast<long>(index));
  if (t.keys.empty())
    std::erase_if(a.tracks, [&](const AnimationTrack& x) { return x.node == node && x.param == param; });
  return {std::move(a), "delete key " + node + "." + param + " at " + seconds_label(at), ""};
}

SetAnimation move_key(const Graph& graph, const std::string& node, const std::string& param, size_t index,
                      double seconds) {
  Animation a = timing_of(graph);
  AnimationTrack& t = track_or_throw(a, node, param, index);
  seconds = std::clamp(seconds, 0.0, a.duration);
  const double from = t.keys[index].time;
  // A key never lands within half a frame of its neighbours: they would be one frame.
  const double half_frame = 0.5 / a.fps;
  if ((index > 0 && seconds < t.keys[index - 1].time + half_frame) ||
      (index + 1 < t.keys.size() && seconds > t.keys[index + 1].time - half_frame))
    refuse("a key cannot move onto or past another key of " + node + "." + param);
  t.keys[index].time = seconds;
  return {std::move(a), "move key " + node + "." + param + " from " + seconds_label(from),
          "move-key:" + node + "." + param + "#" + std::to_string(index)};
}

std::vector<KeyRef> keys_at(const Graph& graph, const std::string& node, double seconds) {
  std::vector<KeyRef> out;
  if (!graph.animation) return out;
  for (const AnimationTrack& t : graph.animation->tracks)
    if (t.node == node)
      if (auto k = key_at(t, seconds, graph.animation->fps)) out.push_back({t.node, t.param, *k});
  return out;
}

// Each key's edit is built on the graph the previous ones left, so they add up to one section.
SetAnimation move_keys(const Graph& graph, const std::vector<KeyRef>& keys, double seconds) {
  if (keys.empty()) refuse("no key to move");
  Graph g = graph;
  SetAnimation edit;
  for (const KeyRef& k : keys) {
    edit = move_key(g, k.node, k.param, k.index, seconds);
    g.animation = edit.animation;
  }
  if (keys.size() > 1) edit.label = "move " + std::to_string(keys.size()) + " keys of " + keys.front().node;
  edit.merge_key =
      "move-keys:" + keys.front().node + "." + keys.front().param + "#" + std::to_string(keys.front().index);
  return edit;
}

SetAnimation delete_keys(const Graph& graph, const std::vector<KeyRef>& keys) {
  if (keys.empty()) refuse("no key to delete");
  std::vector<KeyRef> order = keys;  // later keys of a track first: earlier indices stay valid
  std::sort(order.begin(), order.end(), [](const KeyRef& a, const KeyRef& b) { return a.index > b.index; });
  Graph g = graph;
  SetAnimation edit;
  for (const KeyRef& k : order) {
    edit = delete_key(g, k.node, k.param, k.index);
    g.animation = edit.animation;
  }
  if (keys.size() > 1) edit.label = "delete " + std::to_string(keys.size()) + " keys of " + keys.front().node;
  return edit;
}

SetAnimation key_camera(const Graph& graph, const NodeLibrary& library, double seconds, const SetCamera& view) {
  if (!graph_camera(graph, library)) refuse("the output node has no camera");
  Graph g = graph;
  auto key = [&](const std::string& param, std::optional<Value> value) {
    g.animation = set_key(g, library, g.output, param, seconds, std::move(value)).animation;
  };
  key("camera_position", std::vector<double>(view.position.begin(), view.position.end()));
  key("camera_target", std::vector<double>(view.target.begin(), view.target.end()));
  const Node* render = g.find(g.output);
  if (const NodeDef* def = library.find(render->type); def && def->find_param("fov")) key("fov", std::nullopt);
  return {std::move(g.animation), "key camera at " + seconds_label(seconds), "key-camera@" + std::to_string(seconds)};
}

SetAnimation set_timing(const Graph& graph, double duration, double fps, bool loop) {
  if (!std::isfinite(duration) || duration <= 0.0 || duration > 24 * 3600.0)
    refuse("the duration is a positive number of seconds (at most 86400)");
  if (!std::isfinite(fps) || fps <= 0.0 || fps > 1000.0) refuse("fps is a positive number (at most 1000)");
  Animation a = timing_of(graph);
  a.duration = duration;
  a.fps = fps;
  a.loop = loop;
  return {std::move(a), "animation timing", "timing"};
}

SetAnimation set_interpolation(const Graph& graph, const std::string& node, const std::string& param, size_t index,
                               Interpolation interpolation) {
  Animation a = timing_of(graph);
  track_or_throw(a, node, param, index).keys[index].interpolation = interpolation;
  return {std::move(a), "key interpolation " + std::string(interpolation_name(interpolation)), ""};
}

Change apply_animation(Graph& graph, const NodeLibrary& library, const SetAnimation& edit) {
  std::set<std::pair<std::string, std::string>> known;  // problems the graph already had
  for (const auto& d : validate_graph(graph, library)) known.insert({d.pointer, d.message});
  Graph candidate = graph;
  candidate.animation = edit.animation;
  for (const auto& d : validate_graph(candidate, library))
    if (!known.count({d.pointer, d.message})) refuse(d.message);
  graph.animation = edit.animation;
  return Change::Params;
}

}  // namespace fx::editor
