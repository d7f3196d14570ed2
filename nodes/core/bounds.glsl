// Scene bounds (a prelude fragment: no metadata block; engine/src/core/codegen/bounds.cpp): a bound
// is vec4(centre, radius), a sphere that holds every point where the node's field can fall
// below a hit threshold. Radius -1: unbounded (anywhere); -2: empty (a field that is far
// everywhere, an unconnected input). Nodes' "bound" metadata combines them with these helpers.
const vec4 FX_BOUND_ALL = vec4(0.0, 0.0, 0.0, -1.0);
const vec4 FX_BOUND_NONE = vec4(0.0, 0.0, 0.0, -2.0);

bool fx_bound_is_none(vec4 b) { return b.w < -1.5; }

// The smallest sphere holding both.
vec4 fx_bound_union(vec4 a, vec4 b) {
  if (fx_bound_is_none(a)) return b;
  if (fx_bound_is_none(b)) return a;
  if (a.w < 0.0 || b.w < 0.0) return FX_BOUND_ALL;
  vec3 d = b.xyz - a.xyz;
  float l = length(d);
  if (l + b.w <= a.w) return a;
  if (l + a.w <= b.w) return b;
  float r = 0.5 * (l + a.w + b.w);
  return vec4(a.xyz + d * ((r - a.w) / l), r);
}

// A sphere holding the intersection: the smaller of the two (both hold it).
vec4 fx_bound_intersect(vec4 a, vec4 b) {
  if (fx_bound_is_none(a) || fx_bound_is_none(b)) return FX_BOUND_NONE;
  if (a.w < 0.0) return b;
  if (b.w < 0.0) return a;
  if (length(b.xyz - a.xyz) > a.w + b.w) return FX_BOUND_NONE;
  return a.w <= b.w ? a : b;
}

vec4 fx_bound_grow(vec4 b, float margin) { return b.w < 0.0 ? b : vec4(b.xyz, b.w + margin); }
vec4 fx_bound_translate(vec4 b, vec3 offset) { return b.w < 0.0 ? b : vec4(b.xyz + offset, b.w); }
vec4 fx_bound_scale(vec4 b, float factor) { return b.w < 0.0 ? b : b * factor; }
// The z_up node's: a centre given z up, seen y up.
vec4 fx_bound_z_up(vec4 b) { return b.w < 0.0 ? b : vec4(b.xzy, b.w); }

// Centred on the origin: what any map that keeps |p| (rotations, twists about an axis through
// the origin, mirrors through it) does to a sphere, whatever it does to the centre.
vec4 fx_bound_about_origin(vec4 b) { return b.w < 0.0 ? b : vec4(0.0, 0.0, 0.0, length(b.xyz) + b.w); }
