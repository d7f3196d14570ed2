// SPDX-License-Identifier: MIT
// Tracks as GLSL: one function per animated param over constant tables of its segments (a
// binary search for the segment, then the cubic Hermite with the tangents the host computed,
// fx/animation.h, track_segments), so the exported Shadertoy plays the curve the host evaluates.
#include "tracks.h"

#include "text_util.h"

namespace fx::passes {

namespace {

std::string literal(const std::vector<double>& c) {
  if (c.size() == 1) return glsl_float(c[0]);
  std::string s = "vec" + std::to_string(c.size()) + "(";
  for (size_t i = 0; i < c.size(); ++i) s += (i ? ", " : "") + glsl_float(c[i]);
  return s + ")";
}

// `const type name[n] = type[n](...);`, eight elements a line.
std::string table(const std::string& type, const std::string& name, const std::vector<std::string>& elements) {
  const std::string n = std::to_string(elements.size());
  std::string out = "const " + type + " " + name + "[" + n + "] = " + type + "[" + n + "](";
  for (size_t k = 0; k < elements.size(); ++k) {
    if (k % 8 == 0) out += "\n  ";
    out += elements[k] + (k + 1 < elements.size() ? (k % 8 == 7 ? "," : ", ") : "");
  }
  return out + ");\n";
}

}  // namespace

const AnimationTrack* animated_track(const Graph& graph, const std::string& node, const std::string& param) {
  return graph.animation ? graph.animation->find(node, param) : nullptr;
}

std::string shadertoy_track_glsl(const Animation& animation, const AnimationTrack& track, const ParamDef& param,
                                 const std::string& uniform) {
  const std::vector<TrackSegment> segments = track_segments(track);
  const std::vector<double> first = value_components(track.keys.front().value);
  const std::string type = first.size() == 1 ? "float" : "vec" + std::to_string(first.size());
  const std::string fn = "fx_track_" + uniform;
  std::string out;
  if (segments.empty()) {
    out = type + " " + fn + "(float t) { return " + literal(first) + "; }  // 1 key\n";
  } else {
    // The segment table: key times and values, and per segment its length (as the host divides
    // by it), its tangents and whether it steps. Tables rather than one `if` per segment: glslang
    // took 15 s over a chain of 1e5 (docs/PERFORMANCE.md, "Graph size").
    const size_t keys = segments.size() + 1;
    std::vector<std::string> times, values, lengths, m0, m1, steps;
    for (const TrackSegment& s : segments) {
      times.push_back(glsl_float(s.t0));
      values.push_back(literal(s.v0));
      lengths.push_back(glsl_float(s.t1 - s.t0));
      m0.push_back(literal(s.m0));
      m1.push_back(literal(s.m1));
      steps.push_back(s.interpolation == Interpolation::Step ? "true" : "false");
    }
    times.push_back(glsl_float(segments.back().t1));
    values.push_back(literal(segments.back().v1));
    out += table(type, fn + "_v", values) + table("float", fn + "_t", times) + table("float", fn + "_len", lengths) +
           table(type, fn + "_m0", m0) + table(type, fn + "_m1", m1) + table("bool", fn + "_step", steps);
    // Halving [0, keys - 1] until one segment is left: ceil(log2(keys - 1)) steps.
    int halvings = 0;
    while ((size_t{1} << halvings) < keys - 1) ++halvings;
    const std::string last = std::to_string(keys - 1);
    out += type + " " + fn + "(float t) {  // " + std::to_string(keys) + " keys\n";
    out += "  if (t <= " + fn + "_t[0]) return " + fn + "_v[0];\n";
    out += "  if (t >= " + fn + "_t[" + last + "]) return " + fn + "_v[" + last + "];\n";
    out += "  int lo = 0, hi = " + last + ";  // " + fn + "_t[lo] <= t < " + fn + "_t[hi]\n";
    out += "  for (int k = 0; k < " + std::to_string(halvings) + "; ++k) {\n";
    out += "    int mid = (lo + hi) / 2;\n";
    out += "    if (t < " + fn + "_t[mid]) hi = mid; else lo = mid;\n";
    out += "  }\n";
    out += "  if (" + fn + "_step[lo]) return " + fn + "_v[lo];\n";
    out += "  float s = (t - " + fn + "_t[lo]) / " + fn + "_len[lo];\n";
    out += "  float s2 = s * s, s3 = s2 * s;\n";
    out += "  return (2.0 * s3 - 3.0 * s2 + 1.0) * " + fn + "_v[lo] + (s3 - 2.0 * s2 + s) * " + fn +
           "_m0[lo] + (3.0 * s2 - 2.0 * s3) * " + fn + "_v[lo + 1] + (s3 - s2) * " + fn + "_m1[lo];\n}\n";
  }
  std::string time = animation.loop ? "mod(iTime, " + glsl_float(animation.duration) + ")" : "iTime";
  std::string value = fn + "(" + time + ")";
  if (param.type == ParamType::Int) value = "int(floor(" + value + " + 0.5))";
  out += "#define " + uniform + " " + value;
  return out;
}

}  // namespace fx::passes
