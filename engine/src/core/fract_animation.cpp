// SPDX-License-Identifier: MIT
#include "fract_animation.h"

#include <algorithm>
#include <cmath>
#include <string_view>
#include <vector>

namespace fx {

namespace {

constexpr double kFps = 30.0;            // Mandelbulber2 renders frames; a video of them plays at 30
constexpr size_t kMostFlightKeys = 200;  // a flight's frames are thinned to about this many keys

std::vector<std::string> cells(const std::string& row) {
  std::vector<std::string> out;
  size_t at = 0;
  while (true) {
    const size_t end = row.find(';', at);
    out.push_back(row.substr(at, end == std::string::npos ? std::string::npos : end - at));
    if (end == std::string::npos) break;
    at = end + 1;
  }
  while (!out.empty() && out.back().empty()) out.pop_back();  // a trailing ';'
  return out;
}

// "main_camera_x" -> "main_parameters/camera" and component "x"; "fractal0_power" ->
// "fractal_1/power". A name without a known prefix gives "".
struct Column {
  std::string key;  // "section/key"
  char component;   // 'x', 'y', 'z', 'w' or 'R', 'G', 'B'; 0 for a number
};
Column column(const std::string& name) {
  std::string section, key;
  if (name.rfind("main_", 0) == 0) {
    section = "main_parameters";
    key = name.substr(5);
  } else if (name.rfind("fractal", 0) == 0 && name.size() > 9 && std::isdigit(static_cast<unsigned char>(name[7])) &&
             name[8] == '_') {
    section = "fractal_" + std::to_string(name[7] - '0' + 1);
    key = name.substr(9);
  } else {
    return {"", 0};
  }
  char component = 0;
  if (key.size() > 2 && key[key.size() - 2] == '_' &&
      std::string_view("xyzwRGB").find(key.back()) != std::string_view::npos) {
    component = key.back();
    key.resize(key.size() - 2);
  }
  return {section + "/" + key, component};
}

Interpolation interpolation(const std::string& morph) {
  if (morph.rfind("morphNone", 0) == 0) return Interpolation::Step;
  if (morph.rfind("morphLinear", 0) == 0) return Interpolation::Linear;
  return Interpolation::Smooth;  // morphAkima, morphCatMullRom and their Angle forms
}

}  // namespace

std::optional<Animation> import_fract_animation(FractReader& r, const AnimationTargets& targets) {
  const FractFile& file = r.file();
  // The keyframes when there are some, else a flight's frames.
  std::string name;
  for (const char* t : {"keyframes", "frames"})
    if (auto it = file.tables.find(t); it != file.tables.end() && it->second.size() >= 2 && name.empty()) name = t;
  if (name.empty()) return std::nullopt;
  if (auto it = file.tables.find("frames"); name == "keyframes" && it != file.tables.end() && it->second.size() >= 2)
    r.note("[frames]: " + std::to_string(it->second.size() - 1) + " rows of a flight not imported (the keyframes are)");
  const std::vector<FractValue>& rows = file.tables.at(name);
  const auto refuse = [&](const FractValue& row, const std::string& why) {
    Diagnostic d;
    d.file = file.path;
    d.line = row.line;
    d.message = "[" + name + "]: " + why;
    throw InputError({d});
  };
  const std::vector<std::string> header = cells(rows[0].text);
  if (header.empty() || header[0] != "frame") refuse(rows[0], "the first row names the columns, from 'frame'");

  // The parameters: runs of columns with one key (a vector's components), in the header's order.
  struct Group {
    std::string key, label;  // "main_parameters/camera", "main_camera"
    size_t first = 0, count = 0;
  };
  std::vector<Group> groups;
  for (size_t c = 1; c < header.size(); ++c) {
    const Column col = column(header[c]);
    if (!groups.empty() && groups.back().key == col.key && col.component && !col.key.empty()) ++groups.back().count;
    else
      groups.push_back({col.key.empty() ? header[c] : col.key,
                        col.component ? header[c].substr(0, header[c].size() - 2) : header[c], c, 1});
  }
  std::vector<std::string> morphs;
  std::vector<const FractValue*> data;
  for (size_t i = 1; i < rows.size(); ++i) {
    if (rows[i].text.rfind("interpolation;", 0) == 0) morphs = cells(rows[i].text);
    else data.push_back(&rows[i]);
  }
  if (data.empty()) return std::nullopt;
  const double frames_per_key =
      name == "keyframes" ? std::max(1.0, r.number("main_parameters", "frames_per_keyframe", 100)) : 1.0;
  const size_t thin = name == "frames" ? (data.size() + kMostFlightKeys - 1) / kMostFlightKeys : 1;

  // Each row's time and numbers.
  std::vector<double> times;
  std::vector<std::vector<double>> values;
  for (size_t i = 0; i < data.size(); ++i) {
    if (i % thin != 0 && i + 1 != data.size()) continue;
    const std::vector<std::string> row = cells(data[i]->text);
    if (row.size() != header.size())
      refuse(*data[i], std::to_string(row.size()) + " cells where the header names " + std::to_string(header.size()));
    std::vector<double> numbers;
    for (size_t c = 0; c < row.size(); ++c)
      numbers.push_back(fract_number(file, {row[c], data[i]->line}, c < header.size() ? header[c] : "frame"));
    const double t = numbers[0] * frames_per_key / kFps;
    if (!times.empty() && !(t > times.back())) refuse(*data[i], "frame " + row[0] + " is not after the row before it");
    times.push_back(t);
    values.push_back(std::move(numbers));
  }

  Animation a;
  a.fps = kFps;
  a.duration = std::max(times.back(), 1.0 / kFps);
  for (size_t g = 0; g < groups.size(); ++g) {
    const Group& group = groups[g];
    const auto target = targets.find(group.key);
    const bool vector = target != targets.end() && target->second.map != AnimatedParam::Map::Same &&
                        target->second.map != AnimatedParam::Map::Fov;
    if (target == targets.end() || group.count != (vector ? 3u : 1u)) {
      r.note("[" + name + "] " + group.label + ": not animated (the param is not imported, or not as it is)");
      continue;
    }
    AnimationTrack track{target->second.node, target->second.param, {}};
    const Interpolation curve = g + 1 < morphs.size() ? interpolation(morphs[g + 1]) : Interpolation::Smooth;
    for (size_t k = 0; k < times.size(); ++k) {
      const double* v = &values[k][group.first];
      Value value;
      switch (target->second.map) {
        case AnimatedParam::Map::Same:
          value = r.within(target->second.type, target->second.param, v[0], "[" + name + "] " + group.label);
          break;
        case AnimatedParam::Map::Fov:
          value = r.within("render", "fov", 2.0 * std::atan(0.5 * v[0]) * 180.0 / 3.14159265358979323846,
                           "[" + name + "] " + group.label);
          break;
        case AnimatedParam::Map::Point: value = std::vector<double>{v[0], v[2], v[1]}; break;
        case AnimatedParam::Map::Direction: {
          const double l = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
          value = l > 0 ? std::vector<double>{v[0] / l, v[2] / l, v[1] / l} : std::vector<double>{0, 1, 0};
          break;
        }
      }
      track.keys.push_back({times[k], value, curve});
    }
    a.tracks.push_back(std::move(track));
  }
  if (thin > 1)
    r.note("[frames]: " + std::to_string(data.size()) + " frames of a flight, every " + std::to_string(thin) +
           "th kept as a key (" + std::to_string(times.size()) + " keys)");
  if (a.tracks.empty()) return std::nullopt;
  return a;
}

}  // namespace fx
