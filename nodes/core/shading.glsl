// Shading helpers shared by the light and effect nodes (a prelude fragment: no metadata block).
// They march the scene through fx_scene(), declared in the prelude.

// The ray's interval inside the scene's bounding sphere (t_near, t_far; t_far < t_near when it
// misses), defined by the output node (its bound_radius param; the whole ray when 0).
vec2 fx_scene_bounds(vec3 ro, vec3 rd);

// The least hit threshold of shadow rays, set by the output node for each shaded point (its
// shadow_footprint param times the pixel footprint there); 0 leaves the light's own threshold.
float fx_shadow_eps = 0.0;

// The hit threshold of a shadow ray at t: the light's own (eps), growing to the footprint's
// only at 0.1 of the way: a footprint wider than the ray's start off the surface would
// otherwise count the shaded surface itself as the occluder (every pixel in shadow at low
// resolutions, where a pixel is wide).
float fx_shadow_threshold(float t, float eps) { return max(eps, min(fx_shadow_eps, 0.1 * t)); }

// Shadow-ray march steps taken for the pixel, for the renderer's stats mode (fx_mode 3).
float fx_stat_shadow_steps = 0.0;

// Hard shadow (the seed's shadow ray): 1.0 when nothing lies between ro and ro + rd * tmax,
// else 0.0. The march is bounded by `steps`; hits count when d < eps.
float fx_shadow_hard(vec3 ro, vec3 rd, float tmax, float eps, int steps) {
  float t = 0.0;
  for (int i = 0; i < steps; i++) {
    fx_stat_shadow_steps += 1.0;
    float d = fx_scene(ro + rd * t).d;
    if (d < fx_shadow_threshold(t, eps)) return 0.0;
    t += d;
    if (t > tmax) return 1.0;
  }
  return fx_shadow_exhausted;  // lit, except where the path integrator or fog asks (core/pathtrace.glsl)
}

// Soft shadow (Quilez, with the improved penumbra estimate): 0 in full shadow, 1 in full light;
// larger k gives harder edges.
float fx_shadow_soft(vec3 ro, vec3 rd, float tmax, float eps, float k, int steps) {
  float res = 1.0;
  float t = 0.0;
  float ph = 1e10;
  for (int i = 0; i < steps; i++) {
    fx_stat_shadow_steps += 1.0;
    float h = fx_scene(ro + rd * t).d;
    if (h < fx_shadow_threshold(t, eps)) return 0.0;
    float y = h * h / (2.0 * ph);
    float dd = sqrt(max(h * h - y * y, 0.0));
    res = min(res, k * dd / max(t - y, 1e-6));
    if (res < 0.001) return 0.0;  // early exit: already in full shadow
    ph = h;
    t += h;
    if (t > tmax) break;
  }
  return clamp(res, 0.0, 1.0);
}

// Visibility of a light from a surface point: mode 0 none, 1 hard, 2 soft. The ray starts
// `bias` off the surface along the normal and counts hits below a quarter of the bias. It is
// bounded: it stops where it leaves the scene's bounding sphere (nothing lies beyond it).
float fx_light_visibility(Surface s, vec3 l, float tmax, int mode, float bias, float k, int steps) {
  if (mode == 0) return 1.0;
  vec3 ro = s.p + s.n * bias;
  tmax = min(tmax, fx_scene_bounds(ro, l).y);
  if (tmax <= 0.0) return 1.0;
  float eps = 0.25 * bias;
  if (mode == 1) return fx_shadow_hard(ro, l, tmax, eps, steps);
  return fx_shadow_soft(ro, l, tmax, eps, k, steps);
}

// Phong shading of one light of colour lcol from direction l (normalised, towards the light).
// shadow_strength: how much of the direct light a full shadow removes (the seed's
// shadowDiffuse = 1 - shadow_strength). Returns diffuse + specular only (no ambient).
vec3 fx_phong_term(Surface s, vec3 albedo, vec3 l, vec3 lcol, float diffuse, float specular,
                   float shininess, float vis, float shadow_strength) {
  float dif = clamp(dot(s.n, l) * diffuse, 0.0, 1.0);
  vec3 h = normalize(l - s.rd);
  float spe = specular * pow(clamp(dot(s.n, h), 0.0, 1.0), shininess) * step(0.0, dot(s.n, l));
  float shade = mix(1.0, vis, shadow_strength);
  return lcol * shade * (albedo * dif + vec3(spe));
}
