// SPDX-License-Identifier: MIT
// The conventions below were found by fitting Mandelbulber2's renders of one-primitive scenes
// (hit masks, docs/import.md): its keys' defaults are not listed by `mandelbulber2 --list`.
#include "fract_primitives.h"

#include <algorithm>
#include <map>
#include <set>
#include <vector>

namespace fx {

namespace {

using Vec = std::vector<double>;
constexpr const char* kMain = "main_parameters";

struct Primitive {
  std::string kind;
  int n = 0;
  std::string prefix;  // "primitive_box_2_"
};

// Every primitive the scene enables, in kind-and-number order.
std::vector<Primitive> enabled_primitives(FractReader& r) {
  std::set<std::pair<std::string, int>> seen;
  if (const FractSection* s = r.file().section(kMain))
    for (const auto& [key, value] : s->values) {
      if (key.rfind("primitive_", 0) != 0) continue;
      const size_t kind_end = key.find('_', 10);
      if (kind_end == std::string::npos) continue;
      const size_t n_end = key.find('_', kind_end + 1);
      if (n_end == std::string::npos) continue;
      const std::string number = key.substr(kind_end + 1, n_end - kind_end - 1);
      if (number.empty() || number.size() > 3 || number.find_first_not_of("0123456789") != std::string::npos) continue;
      seen.insert({key.substr(10, kind_end - 10), std::stoi(number)});
    }
  std::vector<Primitive> out;
  for (const auto& [kind, n] : seen) {
    const std::string prefix = "primitive_" + kind + "_" + std::to_string(n) + "_";
    if (r.flag(kMain, prefix + "enabled", false)) out.push_back({kind, n, prefix});
  }
  return out;
}

Vec vec(const std::array<double, 3>& v) { return {v[0], v[1], v[2]}; }

}  // namespace

std::string place_in_scene(GraphBuilder& b, const std::string& tag, std::string sdf,
                           const std::array<double, 3>& position, const std::array<double, 3>& rotation,
                           const std::array<double, 3>& repeat, double y) {
  const auto wrap = [&](const std::string& hint, const std::string& type, std::map<std::string, Value> params) {
    const std::string id = b.add(hint, type, std::move(params), {-200, y});
    b.link(sdf, id, "in");
    sdf = id;
  };
  if (repeat != std::array<double, 3>{0, 0, 0}) {
    Vec period;
    for (double c : repeat) period.push_back(c > 0 ? std::clamp(c, 0.001, 1000.0) : 1000.0);
    wrap(tag + "_repeat", "repeat", {{"period", period}});
  }
  // Each rotate node evaluates its input at the inversely turned point: -angle, z innermost.
  const Vec axes[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  for (int a = 2; a >= 0; --a)
    if (rotation[a] != 0.0) wrap(tag + "_turn", "rotate", {{"axis", axes[a]}, {"angle", -rotation[a]}});
  if (position != std::array<double, 3>{0, 0, 0}) wrap(tag + "_at", "translate", {{"offset", vec(position)}});
  return sdf;
}

std::string add_fract_primitives(GraphBuilder& b, FractReader& r) {
  std::string joined;
  double y = 600.0;
  for (const Primitive& p : enabled_primitives(r)) {
    const auto key = [&](const char* field) { return p.prefix + field; };
    const std::string tag = p.kind + "_" + std::to_string(p.n);
    std::string sdf;
    const auto wrap = [&](const std::string& hint, const std::string& type, std::map<std::string, Value> params,
                          const std::string& port = "in") {
      const std::string id = b.add(hint, type, std::move(params), {-200, y});
      b.link(sdf, id, port);
      sdf = id;
    };
    // The shape, about the origin of its own frame (z its axis).
    if (p.kind == "sphere") {
      sdf = b.add(tag, "sphere",
                  {{"radius", r.within("sphere", "radius", r.number(kMain, key("radius"), 1), key("radius"))}},
                  {-340, y});
    } else if (p.kind == "box") {
      // size: the full extents; rounding grows the box outwards.
      const auto size = r.vec3(kMain, key("size"), {1, 1, 1});
      const double rounding = std::max(0.0, r.number(kMain, key("rounding"), 0));
      Vec half;
      for (double c : size) half.push_back(std::clamp(0.5 * std::abs(c) + rounding, 0.001, 100.0));
      sdf = rounding > 0
                ? b.add(tag, "rounded_box",
                        {{"size", half}, {"radius", r.within("rounded_box", "radius", rounding, key("rounding"))}},
                        {-340, y})
                : b.add(tag, "box", {{"size", half}}, {-340, y});
    } else if (p.kind == "plane" || p.kind == "water") {
      // Solid below z = 0 of its frame (turned by its rotation); water's waves are not drawn.
      sdf = b.add(tag, "plane", {{"normal", Vec{0, 0, 1}}, {"height", 0.0}}, {-340, y});
      if (p.kind == "water")
        for (const char* wave : {"amplitude", "length", "relative_amplitude", "iterations", "anim_speed"})
          if (r.has(kMain, key(wave))) {
            r.take(kMain, key(wave));
            r.note(key(wave) + ": the water is imported flat, without its waves");
          }
    } else if (p.kind == "cylinder" || p.kind == "torus") {
      // fxplorer's cylinder and torus stand along y; Mandelbulber2's along z.
      if (p.kind == "cylinder") {
        const double radius = r.within("cylinder", "radius", r.number(kMain, key("radius"), 1), key("radius"));
        const double half = std::clamp(0.5 * r.number(kMain, key("height"), 1), 0.001, 100.0);
        if (r.flag(kMain, key("caps"), true)) {
          sdf = b.add(tag, "cylinder", {{"radius", radius}, {"half_height", half}}, {-380, y});
        } else {  // an open tube, a wall of no thickness, cut to its height
          sdf = b.add(tag, "cylinder", {{"radius", radius}, {"half_height", 100.0}}, {-420, y});
          wrap(tag + "_tube", "hollow", {});
          const std::string cut = b.add(tag + "_length", "box", {{"size", Vec{100, half, 100}}}, {-420, y + 30});
          wrap(tag + "_open", "intersection", {}, "a");
          b.link(cut, sdf, "b");
        }
      } else {
        sdf = b.add(
            tag, "torus",
            {{"major_radius", r.within("torus", "major_radius", r.number(kMain, key("radius"), 1), key("radius"))},
             {"minor_radius",
              r.within("torus", "minor_radius", r.number(kMain, key("tube_radius"), 0.2), key("tube_radius"))}},
            {-380, y});
      }
      wrap(tag + "_upright", "rotate", {{"axis", Vec{1, 0, 0}}, {"angle", 90.0}});
    } else {
      r.note("primitive_" + p.kind + "_" + std::to_string(p.n) + ": fxplorer has no " + p.kind + " node; not imported");
      continue;
    }
    sdf = place_in_scene(b, tag, sdf, r.vec3(kMain, key("position"), {0, 0, 0}),
                         r.vec3(kMain, key("rotation"), {0, 0, 0}), r.vec3(kMain, key("repeat"), {0, 0, 0}), y);
    // "Empty": a wall of no thickness (a room seen from inside, the same shape from outside).
    if (r.flag(kMain, key("empty"), false)) wrap(tag + "_empty", "hollow", {});
    for (const char* look : {"color", "reflection", "material_id"}) r.take(kMain, key(look));
    if (joined.empty()) {
      joined = sdf;
    } else {
      const std::string both = b.add("primitives_" + std::to_string(p.n), "union", {}, {-100, y});
      b.link(joined, both, "a");
      b.link(sdf, both, "b");
      joined = both;
    }
    y += 60;
  }
  if (!joined.empty())
    joined = place_in_scene(b, "primitives", joined, r.vec3(kMain, "all_primitives_position", {0, 0, 0}),
                            r.vec3(kMain, "all_primitives_rotation", {0, 0, 0}), {0, 0, 0}, y);
  return joined;
}

}  // namespace fx
