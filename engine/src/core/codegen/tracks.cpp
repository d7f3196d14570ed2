// Tracks as GLSL: one function per animated param, a chain of segments each a cubic Hermite
// with the tangents the host computed (fx/animation.h, track_segments), so the exported
// Shadertoy plays the curve the host evaluates.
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
  std::string out = type + " " + fn + "(float t) {  // " + std::to_string(track.keys.size()) + " keys\n";
  out +=
      "  if (t <= " + glsl_float(segments.empty() ? 0.0 : segments.front().t0) + ") return " + literal(first) + ";\n";
  for (const TrackSegment& s : segments) {
    out += "  if (t < " + glsl_float(s.t1) + ") ";
    if (s.interpolation == Interpolation::Step) {
      out += "return " + literal(s.v0) + ";\n";
      continue;
    }
    out += "{ float s = (t - " + glsl_float(s.t0) + ") / " + glsl_float(s.t1 - s.t0) +
           "; float s2 = s * s, s3 = s2 * s; return (2.0 * s3 - 3.0 * s2 + 1.0) * " + literal(s.v0) +
           " + (s3 - 2.0 * s2 + s) * " + literal(s.m0) + " + (3.0 * s2 - 2.0 * s3) * " + literal(s.v1) +
           " + (s3 - s2) * " + literal(s.m1) + "; }\n";
  }
  out += "  return " + literal(value_components(track.keys.back().value)) + ";\n}\n";
  std::string time = animation.loop ? "mod(iTime, " + glsl_float(animation.duration) + ")" : "iTime";
  std::string value = fn + "(" + time + ")";
  if (param.type == ParamType::Int) value = "int(floor(" + value + " + 0.5))";
  out += "#define " + uniform + " " + value;
  return out;
}

}  // namespace fx::passes
