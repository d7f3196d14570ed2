// SPDX-License-Identifier: MIT
// Keyframe tracks: interpolation (docs/animation.md says why a monotone cubic), and the graph
// file's "animation" section.
#include <algorithm>
#include <cmath>
#include <set>
#include <unordered_map>

#include "animation_io.h"
#include "fx/code_node.h"
#include "json_util.h"
#include "name_table.h"
#include "text_util.h"

namespace fx {

namespace {

constexpr double kMaxDuration = 24 * 3600.0;  // a day of animation; more is a typo
constexpr double kMaxFps = 1000.0;

struct InterpolationName {
  Interpolation type;
  std::string_view name;
};
constexpr InterpolationName kInterpolations[] = {
    {Interpolation::Step, "step"},
    {Interpolation::Linear, "linear"},
    {Interpolation::Smooth, "smooth"},
    {Interpolation::Ease, "ease"},
};

std::vector<std::string> interpolation_names() {
  std::vector<std::string> names;
  for (const auto& i : kInterpolations) names.emplace_back(i.name);
  return names;
}

// Fritsch-Carlson monotone tangents for one component: the weighted harmonic mean of the
// neighbouring secants (Fritsch-Butland, as PCHIP), zero at a local extremum, one-sided at the
// ends, then limited so that alpha^2 + beta^2 <= 9 on every segment.
std::vector<double> monotone_tangents(const std::vector<double>& t, const std::vector<double>& y) {
  const size_t n = t.size();
  std::vector<double> m(n, 0.0);
  if (n < 2) return m;
  std::vector<double> h(n - 1), d(n - 1);
  for (size_t k = 0; k + 1 < n; ++k) {
    h[k] = t[k + 1] - t[k];
    d[k] = (y[k + 1] - y[k]) / h[k];
  }
  m[0] = d[0];
  m[n - 1] = d[n - 2];
  for (size_t k = 1; k + 1 < n; ++k) {
    if (d[k - 1] * d[k] <= 0.0) continue;  // an extremum (or a flat side): the curve rests there
    const double w1 = 2 * h[k] + h[k - 1], w2 = h[k] + 2 * h[k - 1];
    m[k] = (w1 + w2) / (w1 / d[k - 1] + w2 / d[k]);
  }
  for (size_t k = 0; k + 1 < n; ++k) {
    if (d[k] == 0.0) {
      m[k] = m[k + 1] = 0.0;
      continue;
    }
    // A one-sided end tangent against a segment going the other way would overshoot.
    if (m[k] * d[k] < 0.0) m[k] = 0.0;
    if (m[k + 1] * d[k] < 0.0) m[k + 1] = 0.0;
    const double a = m[k] / d[k], b = m[k + 1] / d[k];
    const double s = a * a + b * b;
    if (s > 9.0) {
      const double tau = 3.0 / std::sqrt(s);
      m[k] = tau * a * d[k];
      m[k + 1] = tau * b * d[k];
    }
  }
  return m;
}

std::string key_pointer(size_t track, size_t key) {
  return "/animation/tracks/" + std::to_string(track) + "/keys/" + std::to_string(key);
}

std::string seconds_text(double s) {
  std::string text = glsl_float(s);
  if (text.size() > 2 && text.ends_with(".0")) text.resize(text.size() - 2);
  return text + " s";
}

}  // namespace

std::string_view interpolation_name(Interpolation i) { return table_name(kInterpolations, i); }

std::optional<Interpolation> interpolation_from_name(std::string_view name) {
  return table_type<Interpolation>(kInterpolations, name);
}

const AnimationTrack* Animation::find(std::string_view node, std::string_view param) const {
  for (const auto& t : tracks)
    if (t.node == node && t.param == param) return &t;
  return nullptr;
}

AnimationTrack* Animation::find(std::string_view node, std::string_view param) {
  return const_cast<AnimationTrack*>(static_cast<const Animation*>(this)->find(node, param));
}

int Animation::frame_count() const {
  return std::max(1, static_cast<int>(std::lround(std::clamp(duration * fps, 0.0, 1e9))));
}

double Animation::wrap_time(double seconds) const {
  if (!loop || !(duration > 0.0)) return seconds;
  const double wrapped = std::fmod(seconds, duration);
  return wrapped < 0.0 ? wrapped + duration : wrapped;
}

double Animation::frame_time(long long frame) const { return wrap_time(static_cast<double>(frame) / fps); }

bool is_animatable(ParamType type) { return type != ParamType::Bool && type != ParamType::Enum; }

std::vector<TrackSegment> track_segments(const AnimationTrack& track) {
  const size_t n = track.keys.size();
  std::vector<std::vector<double>> values;
  values.reserve(n);
  for (const auto& key : track.keys) values.push_back(value_components(key.value));
  const size_t components = n > 0 ? values[0].size() : 0;
  std::vector<double> times;
  for (const auto& key : track.keys) times.push_back(key.time);
  // Tangents per component over all keys: a smooth segment next to a step one still takes its
  // slope from the neighbouring keys, so a run of smooth keys is one C1 curve.
  std::vector<std::vector<double>> tangents(components);
  for (size_t c = 0; c < components; ++c) {
    std::vector<double> y;
    for (const auto& v : values) y.push_back(c < v.size() ? v[c] : 0.0);
    tangents[c] = monotone_tangents(times, y);
  }
  std::vector<TrackSegment> segments;
  for (size_t k = 0; k + 1 < n; ++k) {
    TrackSegment s;
    s.t0 = times[k];
    s.t1 = times[k + 1];
    s.interpolation = track.keys[k].interpolation;
    const double h = s.t1 - s.t0;
    for (size_t c = 0; c < components; ++c) {
      const double v0 = c < values[k].size() ? values[k][c] : 0.0;
      const double v1 = c < values[k + 1].size() ? values[k + 1][c] : 0.0;
      double m0 = 0.0, m1 = 0.0;
      switch (s.interpolation) {
        case Interpolation::Step: break;
        case Interpolation::Ease: break;
        case Interpolation::Linear: m0 = m1 = v1 - v0; break;
        case Interpolation::Smooth:
          m0 = tangents[c][k] * h;
          m1 = tangents[c][k + 1] * h;
          break;
      }
      s.v0.push_back(v0);
      s.v1.push_back(v1);
      s.m0.push_back(m0);
      s.m1.push_back(m1);
    }
    segments.push_back(std::move(s));
  }
  return segments;
}

std::vector<double> evaluate_segments(const std::vector<TrackSegment>& segments, ParamType type, double seconds) {
  if (segments.empty()) return {};
  std::vector<double> out;
  if (seconds >= segments.back().t1) {
    out = segments.back().v1;
  } else if (seconds <= segments.front().t0) {
    out = segments.front().v0;
  } else {
    auto it = std::upper_bound(segments.begin(), segments.end(), seconds,
                               [](double t, const TrackSegment& s) { return t < s.t1; });
    const TrackSegment& s = *it;
    if (s.interpolation == Interpolation::Step) {
      out = s.v0;
    } else {
      const double u = (seconds - s.t0) / (s.t1 - s.t0);
      const double u2 = u * u, u3 = u2 * u;
      const double h00 = 2 * u3 - 3 * u2 + 1, h10 = u3 - 2 * u2 + u, h01 = -2 * u3 + 3 * u2, h11 = u3 - u2;
      for (size_t c = 0; c < s.v0.size(); ++c)
        out.push_back(h00 * s.v0[c] + h10 * s.m0[c] + h01 * s.v1[c] + h11 * s.m1[c]);
    }
  }
  if (type == ParamType::Int)
    for (double& v : out) v = std::floor(v + 0.5);
  return out;
}

std::vector<double> evaluate_track(const AnimationTrack& track, ParamType type, double seconds) {
  if (track.keys.size() == 1) {
    std::vector<double> v = value_components(track.keys[0].value);
    if (type == ParamType::Int)
      for (double& x : v) x = std::floor(x + 0.5);
    return v;
  }
  return evaluate_segments(track_segments(track), type, seconds);
}

// ---- the file section

Animation read_animation(const nlohmann::json& j, const AnimationError& error) {
  Animation a;
  if (!j.is_object()) {
    error("", "/animation", "\"animation\" must be an object {duration, fps, loop, tracks}");
    return a;
  }
  static const std::vector<std::string> kKeys{"duration", "fps", "loop", "tracks"};
  for (const auto& [key, _] : j.items())
    if (std::find(kKeys.begin(), kKeys.end(), key) == kKeys.end()) {
      std::string hint = nearest_name(key, kKeys);
      error("", "/animation/" + key,
            "unknown field '" + key + "'" +
                (hint.empty() ? " (expected " + join_choices(kKeys) + ")" : " (did you mean '" + hint + "'?)"));
    }
  auto number = [&](const char* key, double& out, double max, const char* what) {
    if (!j.contains(key)) return;
    const auto& v = j[key];
    if (!v.is_number() || !std::isfinite(v.get<double>()) || !(v.get<double>() > 0.0) || v.get<double>() > max)
      error("", std::string("/animation/") + key,
            std::string("\"") + key + "\" must be " + what + ", not " +
                (v.is_number() ? v.dump() : json_util::describe_json(v)));
    else out = v.get<double>();
  };
  number("duration", a.duration, kMaxDuration, "a positive number of seconds (at most 86400)");
  number("fps", a.fps, kMaxFps, "a positive number of frames per second (at most 1000)");
  if (j.contains("loop")) {
    if (j["loop"].is_boolean()) a.loop = j["loop"].get<bool>();
    else error("", "/animation/loop", "\"loop\" must be true or false");
  }
  if (!j.contains("tracks")) return a;
  if (!j["tracks"].is_array()) {
    error("", "/animation/tracks", "\"tracks\" must be an array");
    return a;
  }
  for (size_t i = 0; i < j["tracks"].size(); ++i) {
    const auto& t = j["tracks"][i];
    const std::string at = "/animation/tracks/" + std::to_string(i);
    AnimationTrack track;
    if (!t.is_object()) {
      error("", at, "a track must be an object {\"param\": \"node.param\", \"keys\": [...]}");
      continue;
    }
    for (const auto& [key, _] : t.items())
      if (key != "param" && key != "keys")
        error("", at + "/" + key, "unknown field '" + key + "' (expected param, keys)");
    std::string target = t.contains("param") && t["param"].is_string() ? t["param"].get<std::string>() : "";
    const size_t dot = target.find('.');
    if (dot == std::string::npos || dot == 0 || dot + 1 == target.size() ||
        target.find('.', dot + 1) != std::string::npos) {
      error("", at + "/param", "\"param\" must be a string \"node.param\", e.g. \"bulb.power\"");
    } else {
      track.node = target.substr(0, dot);
      track.param = target.substr(dot + 1);
    }
    if (!t.contains("keys") || !t["keys"].is_array() || t["keys"].empty()) {
      error(track.node, at + "/keys", "\"keys\" must be a non-empty array of {time, value, interpolation}");
      a.tracks.push_back(std::move(track));
      continue;
    }
    for (size_t k = 0; k < t["keys"].size(); ++k) {
      const auto& kj = t["keys"][k];
      const std::string kat = at + "/keys/" + std::to_string(k);
      AnimationKey key;
      if (!kj.is_object()) {
        error(track.node, kat, "a key must be an object {time, value, interpolation}");
        continue;
      }
      for (const auto& [name, _] : kj.items())
        if (name != "time" && name != "value" && name != "interpolation")
          error(track.node, kat + "/" + name, "unknown field '" + name + "' (expected time, value, interpolation)");
      if (!kj.contains("time") || !kj["time"].is_number() || !std::isfinite(kj["time"].get<double>()))
        error(track.node, kat + "/time", "\"time\" must be a number of seconds");
      else key.time = kj["time"].get<double>();
      if (!kj.contains("value")) {
        error(track.node, kat + "/value", "missing \"value\"");
      } else {
        std::string problem;
        if (auto v = json_util::json_to_value(kj["value"], problem)) key.value = std::move(*v);
        else error(track.node, kat + "/value", "key value " + problem);
      }
      if (kj.contains("interpolation")) {
        const auto& ij = kj["interpolation"];
        std::optional<Interpolation> i = ij.is_string() ? interpolation_from_name(ij.get<std::string>()) : std::nullopt;
        if (i) {
          key.interpolation = *i;
        } else {
          std::string hint = ij.is_string() ? nearest_name(ij.get<std::string>(), interpolation_names()) : "";
          error(track.node, kat + "/interpolation",
                "interpolation must be " + join_choices(interpolation_names()) + ", not " +
                    (ij.is_string() ? nlohmann::json(shorten(ij.get<std::string>(), 40)).dump()
                                    : json_util::describe_json(ij)) +
                    (hint.empty() ? "" : " (did you mean '" + hint + "'?)"));
        }
      }
      track.keys.push_back(std::move(key));
    }
    a.tracks.push_back(std::move(track));
  }
  return a;
}

nlohmann::ordered_json animation_to_json(const Animation& a) {
  using ojson = nlohmann::ordered_json;
  ojson out;
  out["duration"] = json_util::value_to_json(a.duration);
  out["fps"] = json_util::value_to_json(a.fps);
  out["loop"] = a.loop;
  ojson tracks = ojson::array();
  for (const auto& t : a.tracks) {
    ojson track;
    track["param"] = t.node + "." + t.param;
    ojson keys = ojson::array();
    for (const auto& k : t.keys) {
      ojson key;
      key["time"] = json_util::value_to_json(k.time);
      key["value"] = json_util::value_to_json(k.value);
      key["interpolation"] = std::string(interpolation_name(k.interpolation));
      keys.push_back(std::move(key));
    }
    track["keys"] = std::move(keys);
    tracks.push_back(std::move(track));
  }
  out["tracks"] = std::move(tracks);
  return out;
}

void validate_animation(const Graph& g, const NodeLibrary& library, const AnimationError& error) {
  if (!g.animation) return;
  const Animation& a = *g.animation;
  std::unordered_map<std::string, const Node*> nodes;
  std::vector<std::string> ids;
  for (const auto& n : g.nodes) {
    nodes.emplace(n.id, &n);
    ids.push_back(n.id);
  }
  std::set<std::string> driven;
  for (const auto& l : g.links) driven.insert(l.to.node + "." + l.to.port);
  std::unordered_map<std::string, size_t> first_track;
  for (size_t i = 0; i < a.tracks.size(); ++i) {
    const AnimationTrack& t = a.tracks[i];
    const std::string at = "/animation/tracks/" + std::to_string(i);
    if (t.node.empty()) continue;  // the reader reported the name
    const std::string name = t.node + "." + t.param;
    auto it = nodes.find(t.node);
    if (it == nodes.end()) {
      std::string hint = nearest_name(t.node, ids);
      error(t.node, at + "/param",
            "track of missing node '" + t.node + "'" + (hint.empty() ? "" : " (did you mean '" + hint + "'?)"));
      continue;
    }
    const NodeDef* def = definition_of(*it->second, library);
    if (!def) continue;  // unknown type: reported at the node
    const ParamDef* p = def->find_param(t.param);
    if (!p) {
      std::vector<std::string> names;
      for (const auto& pd : def->params)
        if (is_animatable(pd.type)) names.push_back(pd.name);
      std::string hint = nearest_name(t.param, names);
      error(t.node, at + "/param",
            "node type '" + def->name + "' has no param '" + t.param + "'" +
                (hint.empty() ? "" : " (did you mean '" + hint + "'?)") +
                (names.empty() ? "; it has no animatable params" : "; animatable: " + join_choices(names)));
      continue;
    }
    if (!is_animatable(p->type)) {
      error(t.node, at + "/param",
            "param " + name + " is " + std::string(param_type_name(p->type)) +
                " and cannot be animated (numbers and vectors can)");
      continue;
    }
    if (driven.count(name)) {
      error(t.node, at + "/param", "param " + name + " is driven by a link; a track cannot animate it too");
      continue;
    }
    if (auto [prev, fresh] = first_track.emplace(name, i); !fresh) {
      error(t.node, at + "/param",
            "second track of " + name + " (the first is /animation/tracks/" + std::to_string(prev->second) + ")");
      continue;
    }
    for (size_t k = 0; k < t.keys.size(); ++k) {
      const AnimationKey& key = t.keys[k];
      const std::string kat = key_pointer(i, k);
      if (key.time < 0.0 || key.time > a.duration)
        error(t.node, kat + "/time",
              "key at " + seconds_text(key.time) + " is outside the animation (0 to " + seconds_text(a.duration) + ")");
      if (k > 0 && !(key.time > t.keys[k - 1].time))
        error(t.node, kat + "/time",
              "key at " + seconds_text(key.time) + " is not after the previous key (" +
                  seconds_text(t.keys[k - 1].time) + "): keys go in time order, one per time");
      std::string problem;
      if (!json_util::check_value(key.value, *p, problem))
        error(t.node, kat + "/value", "key value for " + name + ": " + problem);
    }
  }
}

}  // namespace fx
