// SPDX-License-Identifier: MIT
// The host side of scene bounds (fx/scene_bound.h): whether the nodes declare one, how far the
// rays of a baked render reach, and the shell arithmetic of the probed bound (issue 12).
//
// The probed bound (fx/bound_probe.h), derived. The sphere tracer's one assumption is that the
// field's value d(p) is a lower bound of the distance from p to the surface: the open ball of
// radius d(p) about p holds no surface. Sample the field at points s_i = R_out u_i on the sphere
// of radius R_out about the origin, where every direction u lies within the angle theta of the
// direction u_i of some sample (theta: the covering angle, probe_shell). Take a point x = rho u
// with rho <= R_out and its sample s_i. Then
//   |x - s_i|^2 = (R_out - rho)^2 + 2 rho R_out (1 - cos angle(u, u_i))
//              <= (R_out - rho)^2 + k,          k = 2 R_out^2 (1 - cos theta),
// so x lies in the empty ball of s_i as soon as R_out - rho < sqrt(d_i^2 - k). With
// a = min_i sqrt(d_i^2 - k), no surface lies in R_out - a < |x| <= R_out: the scene inside
// R_out lies within R = R_out - a, and R_out is chosen (probe_reach) so that no ray of the render
// leaves it. (To first order in theta the margin R - (R_out - min d_i) is R_out^2 theta^2 / 2d.)
// A second shell at radius R repeats the argument inside the first, so the result stays sound
// shell after shell; it pays because a fold chain's far field underestimates by a constant
// factor (de_scale), so each shell's R is a fraction of its radius plus the fractal's size.
//
// The premise is the field's, and far from a fractal it can fail: the Mandelbulb's log estimate
// 0.5 ln|z| |z| / |dz| grows like |p| ln|p| / 2 and overestimates the distance beyond a few
// radii (at 58 it says 118). A lower bound of the distance falls by at most 1 per unit moved, so
// the probe also samples the field at the shell's inner radius and half way to it along the same
// radii (radial_slope) and, where it falls faster (slope L > 1), takes d_i / L instead: if the
// field is L-Lipschitz and not positive on the surface, d / L is a lower bound of the distance.
// That L is measured, not proved; it makes the probe as trustworthy as the march, which takes
// the same field at its word.
#include "fx/scene_bound.h"

#include <algorithm>
#include <cmath>

#include "fx/code_node.h"
#include "fx/codegen_passes.h"
#include "fx/graph_validation.h"

namespace fx {

namespace {

// A validated, flat graph and its index (groups flattened, as the code generator sees it).
struct FlatIndex {
  Graph flat;
  passes::GraphIndex index;
};

FlatIndex flat_index(const Graph& graph, const NodeLibrary& library) {
  FlatIndex out;
  if (!passes::has_groups(graph, library)) {
    out.flat = graph;
    out.index = passes::index_graph(out.flat, library);
    return out;
  }
  size_t omitted = 0;
  auto problems = validate_graph(graph, library, "", &omitted);
  if (!problems.empty()) throw InputError(std::move(problems), omitted);
  out.flat = passes::flatten_groups(graph, library).graph;
  out.index = passes::index_valid_graph(out.flat, library);
  return out;
}

std::vector<double> param_value(const Node& node, const NodeDef& def, const std::string& name) {
  const ParamDef* p = def.find_param(name);
  auto it = node.params.find(name);
  const Value& v = it != node.params.end() ? it->second : (p ? p->default_value : Value{});
  if (const double* d = std::get_if<double>(&v)) return {*d};
  if (const auto* list = std::get_if<std::vector<double>>(&v)) return *list;
  return {};
}

enum class Bound { None, Declared, All };  // empty, a sphere, unbounded

// The text of the innermost call that encloses position `at` of `expr` names fx_bound_intersect.
bool inside_intersect(const std::string& expr, size_t at) {
  int depth = 0;
  for (size_t i = at; i-- > 0;) {
    if (expr[i] == ')') ++depth;
    if (expr[i] == '(' && depth-- == 0) {
      size_t end = i;
      while (end > 0 && expr[end - 1] == ' ') --end;
      return end >= 18 && expr.compare(end - 18, 18, "fx_bound_intersect") == 0;
    }
  }
  return false;
}

// What a node's "bound" expression makes of its inputs' bounds (`bounds`: those of the nodes
// before it in schedule order): the worst of the @port.bound it reads, except that an
// intersection is bounded when either side is (the helpers of nodes/core/bounds.glsl: union,
// translate, scale, grow, about_origin keep an unbounded input unbounded). Nested intersections
// are rare enough to be taken as unions (a probe, not a wrong bound, is what that costs).
Bound node_bound(const passes::GraphIndex& index, int node, const std::vector<Bound>& bounds) {
  const NodeDef& def = *index.defs[node];
  const std::string& expr = def.bound_glsl;
  if (expr.find_first_not_of(" \t\r\n") == std::string::npos) return Bound::All;
  bool any_all = false, any_declared = false, all_in_intersect = true, any_input = false;
  for (size_t at = expr.find('@'); at != std::string::npos; at = expr.find('@', at + 1)) {
    const size_t dot = expr.find(".bound", at);
    if (dot == std::string::npos) continue;
    const PortDef* in = def.find_input(expr.substr(at + 1, dot - at - 1));
    if (in == nullptr) continue;
    Bound b = Bound::All;  // a custom default function: unbounded (input_bound_glsl)
    auto fed = index.feeds[node].find(in->name);
    if (fed != index.feeds[node].end()) b = bounds[static_cast<size_t>(fed->second)];
    else if (in->default_function.empty()) b = Bound::None;
    any_input = true;
    any_all |= b == Bound::All;
    any_declared |= b == Bound::Declared;
    all_in_intersect &= inside_intersect(expr, at);
  }
  if (any_input && any_all) return all_in_intersect && any_declared ? Bound::Declared : Bound::All;
  if (any_input && !any_declared) return Bound::None;
  return Bound::Declared;
}

const Node& output_node(const FlatIndex& f) { return f.flat.nodes[static_cast<size_t>(f.index.output)]; }

}  // namespace

SceneBoundSource scene_bound_source(const Graph& graph, const NodeLibrary& library) {
  const FlatIndex f = flat_index(graph, library);
  const int out = f.index.output;
  const Node& render = output_node(f);
  const NodeDef& def = *f.index.defs[out];
  if (def.find_param("bound_radius") == nullptr) return SceneBoundSource::Off;
  const std::vector<double> radius = param_value(render, def, "bound_radius");
  const bool driven = f.index.feeds[out].count("bound_radius") > 0 ||
                      (f.flat.animation && f.flat.animation->find(render.id, "bound_radius"));
  if (driven || (!radius.empty() && radius[0] > 0.0)) return SceneBoundSource::Explicit;
  if (radius.empty() || radius[0] < 0.0) return SceneBoundSource::Off;
  auto scene = f.index.feeds[out].find("scene");
  if (scene == f.index.feeds[out].end()) return SceneBoundSource::Automatic;  // nothing to hit
  // In schedule order, dependencies first: no recursion, whatever the depth of the graph.
  std::vector<Bound> bounds(f.flat.nodes.size(), Bound::All);
  for (int n : passes::schedule(f.index, passes::reachable_from_output(f.index)))
    bounds[static_cast<size_t>(n)] = node_bound(f.index, n, bounds);
  return bounds[static_cast<size_t>(scene->second)] == Bound::All ? SceneBoundSource::Unbounded
                                                                  : SceneBoundSource::Automatic;
}

std::optional<double> probe_reach(const Graph& graph, const NodeLibrary& library, std::string* why_not) {
  const auto refuse = [why_not](const std::string& why) -> std::optional<double> {
    if (why_not) *why_not = why;
    return std::nullopt;
  };
  const FlatIndex f = flat_index(graph, library);
  const int out = f.index.output;
  const Node& render = output_node(f);
  const NodeDef& def = *f.index.defs[out];
  // Everything the scene input depends on (inputs and param links alike).
  auto scene = f.index.feeds[out].find("scene");
  std::vector<bool> in_scene(f.flat.nodes.size(), false);
  std::vector<int> stack;
  if (scene != f.index.feeds[out].end()) stack.push_back(scene->second);
  while (!stack.empty()) {
    const int n = stack.back();
    stack.pop_back();
    if (in_scene[n]) continue;
    in_scene[n] = true;
    for (const auto& [port, from] : f.index.feeds[n]) stack.push_back(from);
  }
  for (size_t n = 0; n < f.flat.nodes.size(); ++n) {
    if (!in_scene[n]) continue;
    const NodeDef& d = *f.index.defs[n];
    for (const std::string* code : {&d.library_glsl, &d.instance_glsl})
      for (const char* clock : {"fx_time", "fx_frame", "iTime", "iFrame"})
        if (code->find(clock) != std::string::npos) return refuse("node " + f.flat.nodes[n].id + " reads the time");
    if (f.flat.animation)
      for (const AnimationTrack& t : f.flat.animation->tracks)
        if (t.node == f.flat.nodes[n].id) return refuse("node " + t.node + "'s " + t.param + " is animated");
  }
  // The largest magnitude each component of a param takes: its value, or over an animated one's
  // keys (the track overrides the value; no interpolation leaves the interval between two keys).
  const auto extent = [&](const std::string& name) -> std::optional<std::vector<double>> {
    if (f.index.feeds[out].count(name)) return std::nullopt;
    std::vector<double> v = param_value(render, def, name);
    for (double& c : v) c = std::abs(c);
    if (f.flat.animation)
      if (const AnimationTrack* t = f.flat.animation->find(render.id, name); t && !t->keys.empty()) {
        std::fill(v.begin(), v.end(), 0.0);
        for (const AnimationKey& key : t->keys) {
          std::vector<double> k;
          if (const double* d = std::get_if<double>(&key.value)) k = {*d};
          if (const auto* list = std::get_if<std::vector<double>>(&key.value)) k = *list;
          for (size_t c = 0; c < std::min(k.size(), v.size()); ++c) v[c] = std::max(v[c], std::abs(k[c]));
        }
      }
    return v;
  };
  const auto camera = extent("camera_position"), far = extent("max_distance");
  if (!camera || !far) return refuse("the camera or max_distance is driven by a link");
  if (camera->size() != 3 || far->size() != 1) return refuse("the output node has no camera_position/max_distance");
  const double reach = std::hypot((*camera)[0], (*camera)[1], (*camera)[2]) + (*far)[0];
  if (!std::isfinite(reach) || reach <= 0.0) return refuse("the camera's reach is not finite");
  return reach;
}

ProbeShell probe_shell(double radius, int cells) {
  ProbeShell shell;
  shell.points.reserve(static_cast<size_t>(6 * cells * cells));
  const auto on_face = [](int face, double a, double b) {
    std::array<double, 3> p{};
    const int axis = face / 2;
    p[static_cast<size_t>(axis)] = face % 2 ? -1.0 : 1.0;
    p[static_cast<size_t>((axis + 1) % 3)] = a;
    p[static_cast<size_t>((axis + 2) % 3)] = b;
    const double l = std::hypot(p[0], p[1], p[2]);
    for (double& c : p) c /= l;
    return p;
  };
  double cos_min = 1.0;
  for (int face = 0; face < 6; ++face)
    for (int i = 0; i < cells; ++i)
      for (int j = 0; j < cells; ++j) {
        const double a0 = -1.0 + 2.0 * i / cells, a1 = -1.0 + 2.0 * (i + 1) / cells;
        const double b0 = -1.0 + 2.0 * j / cells, b1 = -1.0 + 2.0 * (j + 1) / cells;
        const std::array<double, 3> u = on_face(face, 0.5 * (a0 + a1), 0.5 * (b0 + b1));
        for (double a : {a0, a1})
          for (double b : {b0, b1}) {
            const std::array<double, 3> c = on_face(face, a, b);
            cos_min = std::min(cos_min, u[0] * c[0] + u[1] * c[1] + u[2] * c[2]);
          }
        shell.points.push_back({u[0] * radius, u[1] * radius, u[2] * radius});
      }
  shell.covering_angle = std::acos(std::clamp(cos_min, -1.0, 1.0));
  return shell;
}

std::optional<double> shell_inner_radius(double radius, double covering_angle, const std::vector<float>& distances) {
  if (distances.empty()) return std::nullopt;
  const double k = 2.0 * radius * radius * (1.0 - std::cos(covering_angle));
  double a = radius;
  for (float d : distances) {
    if (!std::isfinite(d) || d <= 0.0f) return std::nullopt;
    const double dd = double(d) * double(d) - k;
    if (dd <= 0.0) return std::nullopt;  // a ball too small to reach its neighbours: a gap
    a = std::min(a, std::sqrt(dd));
  }
  // The GPU's single-precision field: keep a relative 1e-4 of the radius in hand.
  return std::max(radius - a + 1e-4 * radius, 1e-4 * radius);
}

double radial_slope(double outer, const std::vector<float>& at_outer, double inner,
                    const std::vector<float>& at_inner) {
  double slope = 0.0;
  for (size_t i = 0; i < std::min(at_outer.size(), at_inner.size()); ++i) {
    if (!std::isfinite(at_outer[i]) || !std::isfinite(at_inner[i])) return INFINITY;
    slope = std::max(slope, (double(at_outer[i]) - double(at_inner[i])) / (outer - inner));
  }
  return slope;
}

void set_scene_bound(Graph& graph, double radius) {
  Node* render = graph.find(graph.output);
  if (render == nullptr) return;
  render->params["bound_radius"] = radius;
  render->params["bound_center"] = std::vector<double>{0.0, 0.0, 0.0};
}

}  // namespace fx
