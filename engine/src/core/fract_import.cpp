// SPDX-License-Identifier: MIT
#include "fx/fract_import.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <set>
#include <sstream>

#include "fx/diagnostics.h"

namespace fx {

namespace {

using Vec3 = std::array<double, 3>;

// Formula ids and names as Mandelbulber2 2.20 lists them (the ones its examples use most).
struct FormulaName {
  int id;
  const char* name;
};
constexpr FormulaName kFormulaNames[] = {
    {1, "none"},
    {2, "Mandelbulb"},
    {3, "Mandelbulb power 2"},
    {4, "Hypercomplex"},
    {5, "Quaternion"},
    {7, "Menger sponge"},
    {8, "Mandelbox"},
    {10, "Kaleidoscopic IFS"},
    {16, "Box Fold Bulb Pow 2"},
    {103, "Pseudo Kleinian"},
    {110, "Sierpinski 3D"},
    {113, "Menger Smooth"},
};

// Mandelbulber2's defaults for the keys this importer reads (`mandelbulber2 --list`): a file
// stores only what differs from them.
constexpr Vec3 kDefaultCamera{3, -6, 2}, kDefaultTarget{0, 0, 0}, kDefaultTop{-0.1277753, 0.2555506, 0.958314};

Vec3 to_fx(const Vec3& v) { return {v[0], v[2], v[1]}; }  // z up, right-handed -> y up, left-handed

double len(const Vec3& v) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }
Vec3 norm(const Vec3& v) {
  const double l = len(v);
  return l > 0 ? Vec3{v[0] / l, v[1] / l, v[2] / l} : Vec3{0, 1, 0};
}
Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

// The [description]'s text without its HTML tags, whitespace runs as one space, at most 2000 bytes.
std::string plain_text(const std::string& html) {
  std::string out;
  bool in_tag = false, space = false;
  for (char c : html) {
    if (c == '<') in_tag = true;
    else if (c == '>') in_tag = false, space = true;
    else if (!in_tag) {
      if (std::isspace(static_cast<unsigned char>(c)) || static_cast<unsigned char>(c) < 0x20) space = true;
      else {
        if (space && !out.empty()) out += ' ';
        space = false;
        out += c;
      }
    }
    if (out.size() >= 2000) break;
  }
  return out;
}

std::string show(double v) {
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}

// Reads the file's values through here: what is read is "used", the rest goes to the report.
class Reader {
 public:
  explicit Reader(const FractFile& file) : file_(file) {}

  const FractValue* get(const std::string& section, const std::string& key) {
    used_.insert(section + "/" + key);
    return file_.find(section, key);
  }
  double number(const std::string& section, const std::string& key, double fallback) {
    const FractValue* v = get(section, key);
    return v ? fract_number(file_, *v, key) : fallback;
  }
  Vec3 vec3(const std::string& section, const std::string& key, const Vec3& fallback) {
    const FractValue* v = get(section, key);
    if (!v) return fallback;
    const auto n = fract_numbers(file_, *v, key, 3);
    return {n[0], n[1], n[2]};
  }
  bool flag(const std::string& section, const std::string& key, bool fallback) {
    const FractValue* v = get(section, key);
    return v ? fract_bool(file_, *v, key) : fallback;
  }
  std::array<double, 3> colour(const std::string& section, const std::string& key, const std::array<double, 3>& fb) {
    const FractValue* v = get(section, key);
    return v ? fract_colour(file_, *v, key) : fb;
  }
  // Marks a key read without using its value (one the graph gets another way, or refuses).
  void take(const std::string& section, const std::string& key) { used_.insert(section + "/" + key); }
  void note(const std::string& line) { notes_.push_back(line); }

  // Every value of `section` nothing read, as report lines, in the file's order.
  std::vector<std::string> unread(const std::string& section, const std::string& why) const {
    std::vector<std::pair<int, std::string>> lines;
    if (const FractSection* s = file_.section(section))
      for (const auto& [key, value] : s->values)
        if (!used_.count(section + "/" + key)) lines.push_back({value.line, key + " " + value.text + ": " + why});
    std::sort(lines.begin(), lines.end());
    std::vector<std::string> out;
    for (auto& [line, text] : lines) out.push_back(std::move(text));
    return out;
  }
  const std::vector<std::string>& notes() const { return notes_; }
  [[noreturn]] void refuse(const std::string& section, const std::string& key, const std::string& message) const {
    Diagnostic d;
    d.file = file_.path;
    if (const FractValue* v = file_.find(section, key)) d.line = v->line;
    d.message = message;
    throw InputError({d});
  }

 private:
  const FractFile& file_;
  std::set<std::string> used_;
  std::vector<std::string> notes_;
};

// A param value inside the node's limits; a clamped one is reported.
double within(Reader& r, const NodeLibrary& library, const std::string& type, const std::string& param, double v,
              const std::string& key) {
  const NodeDef* def = library.find(type);
  const ParamDef* p = def ? def->find_param(param) : nullptr;
  if (!p || !p->has_range) return v;
  const double c = std::clamp(v, p->min, p->max);
  if (c != v)
    r.note(key + " " + show(v) + ": " + type + "." + param + " goes from " + show(p->min) + " to " + show(p->max) +
           ", so " + show(c));
  return c;
}

constexpr const char* kMain = "main_parameters";
constexpr const char* kFractal1 = "fractal_1";

Node mandelbox_node(Reader& r, const NodeLibrary& library, int iterations, double bailout) {
  Node n{"fractal", "mandelbox", {}, {120, 220}};
  const double scale = r.number(kFractal1, "mandelbox_scale", 2.0);
  const double min_r = r.number(kFractal1, "mandelbox_folding_min_radius", 0.5);
  const double fixed_r = r.number(kFractal1, "mandelbox_folding_fixed_radius", 1.0);
  const double limit = r.number(kFractal1, "mandelbox_folding_limit", 1.0);
  if (const double value = r.number(kFractal1, "mandelbox_folding_value", 2.0); value != 2.0)
    r.note("mandelbox_folding_value " + show(value) + ": the box fold here reflects at the limit (value 2)");
  n.params["scale"] = within(r, library, "mandelbox", "scale", scale, "mandelbox_scale");
  n.params["min_radius2"] =
      within(r, library, "mandelbox", "min_radius2", min_r * min_r, "mandelbox_folding_min_radius");
  n.params["fixed_radius2"] =
      within(r, library, "mandelbox", "fixed_radius2", fixed_r * fixed_r, "mandelbox_folding_fixed_radius");
  n.params["fold_limit"] = within(r, library, "mandelbox", "fold_limit", limit, "mandelbox_folding_limit");
  n.params["iterations"] = within(r, library, "mandelbox", "iterations", iterations, "N");
  n.params["bailout"] = within(r, library, "mandelbox", "bailout", bailout, "bailout");
  return n;
}

Node menger_node(Reader& r, const NodeLibrary& library, int iterations) {
  Node n{"fractal", "menger", {}, {120, 220}};
  // Mandelbulber2's Menger sponge is the classic one: scale 3, corner cubes at (1, 1, 1).
  n.params["iterations"] = within(r, library, "menger", "iterations", iterations, "N");
  return n;
}

}  // namespace

std::string fract_formula_name(int id) {
  for (const auto& f : kFormulaNames)
    if (f.id == id) return f.name;
  return "";
}

FractImport import_fract(const FractFile& file, const NodeLibrary& library) {
  Reader r(file);
  if (!file.section(kMain)) r.refuse(kMain, "", "no [main_parameters] section: not a Mandelbulber2 scene");
  const std::string stem = std::filesystem::path(file.path).stem().string();

  // The formula chain: one formula, no hybrid, no boolean.
  const int formula = static_cast<int>(r.number(kMain, "formula_1", 2));
  const std::string name = fract_formula_name(formula);
  const std::string formula_text = "formula " + std::to_string(formula) + (name.empty() ? "" : " (" + name + ")");
  for (int k = 2; k <= 9; ++k) {
    const std::string key = "formula_" + std::to_string(k);
    if (const int other = static_cast<int>(r.number(kMain, key, 0)); other > 1) {
      if (r.flag(kMain, "hybrid_fractal_enable", false))
        r.refuse(kMain, key,
                 "a hybrid of formulas (" + formula_text + ", " + key + " " + std::to_string(other) +
                     "): hybrids are not imported yet; nothing written");
      if (r.flag(kMain, "boolean_operators", false))
        r.refuse(kMain, key,
                 "a boolean scene (" + formula_text + ", " + key + " " + std::to_string(other) +
                     "): boolean scenes are not imported yet; nothing written");
      r.note(key + " " + std::to_string(other) + ": not drawn by Mandelbulber2 either (no hybrid or boolean on)");
    }
  }
  const int iterations = static_cast<int>(std::clamp(r.number(kMain, "N", 250), 1.0, 1e6));
  const double bailout = r.number(kMain, "bailout", 100);
  Node fractal;
  if (formula == 8) fractal = mandelbox_node(r, library, iterations, bailout);
  else if (formula == 7) fractal = menger_node(r, library, iterations);
  else r.refuse(kMain, "formula_1", formula_text + " has no fxplorer node yet; nothing written");
  if (r.flag(kMain, "julia_mode", false)) r.note("julia_mode true: the Julia form of the formula is not imported");
  r.take(kMain, "hybrid_fractal_enable");
  r.take(kMain, "boolean_operators");

  // The camera: positions mapped (x, y, z) -> (x, z, y), the roll kept as camera_up.
  const Vec3 camera = to_fx(r.vec3(kMain, "camera", kDefaultCamera));
  const Vec3 target = to_fx(r.vec3(kMain, "target", kDefaultTarget));
  const Vec3 up = norm(to_fx(r.vec3(kMain, "camera_top", kDefaultTop)));
  const double fov = r.number(kMain, "fov", 1.0);
  if (const double type = r.number(kMain, "perspective_type", 0); type != 0)
    r.note("perspective_type " + show(type) + ": only the three-point perspective is imported");
  // Derived from camera and target in Mandelbulber2 (it writes them too): nothing more to map.
  for (const char* derived : {"camera_distance_to_target", "camera_rotation"}) r.take(kMain, derived);
  Node render{"render", "render", {}, {400, 200}};
  render.params["camera_position"] = std::vector<double>(camera.begin(), camera.end());
  render.params["camera_target"] = std::vector<double>(target.begin(), target.end());
  render.params["camera_up"] = std::vector<double>(up.begin(), up.end());
  render.params["fov"] =
      within(r, library, "render", "fov", 2.0 * std::atan(0.5 * fov) * 180.0 / 3.14159265358979323846, "fov");
  render.params["max_distance"] =
      within(r, library, "render", "max_distance", r.number(kMain, "view_distance_max", 50), "view_distance_max");

  // The main light: given relative to the camera (alpha across, beta up, in degrees).
  const double alpha = r.number(kMain, "main_light_alpha", -45) * 3.14159265358979323846 / 180.0;
  const double beta = r.number(kMain, "main_light_beta", 45) * 3.14159265358979323846 / 180.0;
  if (!r.flag(kMain, "main_light_position_relative", true))
    r.note("main_light_position_relative false: the light's angles are taken as relative to the camera");
  const Vec3 f = norm({target[0] - camera[0], target[1] - camera[1], target[2] - camera[2]});
  const Vec3 right = norm(cross(up, f)), top = cross(f, right);
  Vec3 towards{};
  for (int c = 0; c < 3; ++c)
    towards[c] = -f[c] * std::cos(alpha) * std::cos(beta) + right[c] * std::sin(alpha) * std::cos(beta) +
                 top[c] * std::sin(beta);
  towards = norm(towards);
  Node sun{"sun", "directional_light", {}, {120, 330}};
  sun.params["direction"] = std::vector<double>(towards.begin(), towards.end());
  const auto light = r.colour(kMain, "main_light_colour", {1, 1, 1});
  sun.params["color"] = std::vector<double>(light.begin(), light.end());
  sun.params["intensity"] = within(r, library, "directional_light", "intensity",
                                   r.number(kMain, "main_light_intensity", 1), "main_light_intensity");
  sun.params["shadows"] = std::string(r.flag(kMain, "shadows_enabled", true) ? "hard" : "none");

  // The background: Mandelbulber2's three-colour gradient, top and bottom.
  const auto sky_top = r.colour(kMain, "background_color_1", {0, 0x95a2 / 65535.0, 1});
  const auto sky_bottom = r.colour(kMain, "background_color_3", {0, 0x2710 / 65535.0, 0x01f4 / 65535.0});
  Node sky{"sky", "background_gradient", {}, {120, 400}};
  sky.params["top"] = std::vector<double>(sky_top.begin(), sky_top.end());
  sky.params["bottom"] = std::vector<double>(sky_bottom.begin(), sky_bottom.end());
  Node paint{"paint", "trap_color", {}, {120, 275}};

  FractImport out;
  out.formula = formula_text;
  Graph& g = out.graph;
  g.title = stem;
  g.description = "Imported from the Mandelbulber2 scene " + std::filesystem::path(file.path).filename().string() +
                  (file.version.empty() ? "" : " (settings version " + file.version + ")") + ": " + formula_text + ".";
  if (const std::string text = plain_text(file.description); !text.empty()) g.description += " " + text;
  g.output = "render";
  g.nodes = {fractal, paint, sun, sky, render};
  g.links = {{{"fractal", "out"}, {"render", "scene"}},
             {{"paint", "out"}, {"render", "color"}},
             {{"sun", "out"}, {"render", "light"}},
             {{"sky", "out"}, {"render", "background"}}};

  out.report = r.notes();
  for (auto& line : r.unread(kMain, "not mapped")) out.report.push_back(std::move(line));
  for (auto& line : r.unread(kFractal1, "not mapped (or another formula's setting, unused)"))
    out.report.push_back(std::move(line));
  for (const auto& [section, s] : file.sections)
    if (section != kMain && section != kFractal1 && !s.values.empty())
      out.report.push_back("[" + section + "]: " + std::to_string(s.values.size()) +
                           " settings not mapped (another formula slot, or a part not imported)");
  if (!file.raw_lines.empty())
    out.report.push_back("[keyframes] / [frames]: " + std::to_string(file.raw_lines.size()) +
                         " lines not imported (animation is not imported yet)");
  return out;
}

}  // namespace fx
