/* fxnode
{
  "name": "sphere_light",
  "category": "light",
  "output": "light",
  "doc": "A spherical area light of uniform radiance (not drawn itself): soft shadows. Path integrator: sampled over the solid angle it covers; direct: a Phong light of the same brightness with a soft shadow as wide as the sphere looks.",
  "inputs": [
    {"name": "add", "type": "light", "optional": true, "doc": "Another light added to this one (chain lights here)."}
  ],
  "params": [
    {"name": "position", "type": "vec3", "default": [6.0, 8.0, -6.0], "min": -1000.0, "max": 1000.0, "doc": "Centre of the sphere."},
    {"name": "radius", "type": "float", "default": 1.0, "min": 0.001, "max": 100.0, "doc": "Radius of the sphere: larger is softer."},
    {"name": "color", "type": "color", "default": [1.0, 0.95, 0.88], "min": 0.0, "max": 1.0, "doc": "Light colour."},
    {"name": "intensity", "type": "float", "default": 100.0, "min": 0.0, "max": 100000.0, "soft_min": 1.0, "soft_max": 1000.0, "scale": "log", "doc": "Radiance of its surface (a unit sphere 10 away lights a white surface facing it about like a Phong light of intensity 0.01 times this)."},
    {"name": "specular", "type": "float", "default": 0.3, "min": 0.0, "max": 4.0, "doc": "Direct integrator: strength of the Blinn-Phong highlight."},
    {"name": "shininess", "type": "float", "default": 32.0, "min": 1.0, "max": 512.0, "doc": "Direct integrator: highlight exponent."},
    {"name": "shadows", "type": "enum", "options": ["none", "soft"], "default": "soft", "doc": "Shadow rays: none, or soft (the sphere's own penumbra)."},
    {"name": "shadow_strength", "type": "float", "default": 1.0, "min": 0.0, "max": 1.0, "doc": "How much of the light a shadow removes."},
    {"name": "shadow_steps", "type": "int", "default": 96, "min": 1, "max": 512, "doc": "Most march steps of a shadow ray."},
    {"name": "bias", "type": "float", "default": 0.002, "min": 0.000001, "max": 1.0, "doc": "How far off the surface the shadow ray starts."}
  ]
}
*/
// The cosine of the half-angle the sphere (centre c, radius r) covers seen from p; 0 from inside.
float fx_sphere_light_cos(vec3 p, vec3 c, float r) {
  float d2 = dot(c - p, c - p);
  return d2 > r * r ? sqrt(1.0 - r * r / d2) : 0.0;
}

// Path integrator: one direction evenly spread over the cone the sphere covers (pdf 1 / solid angle),
// shadow ray to the sphere's surface. Returns BRDF * cos * radiance * solid angle * visibility.
vec3 fx_sphere_light_sample(Surface s, vec3 albedo, vec3 c, float r, vec3 le, int shadows, float strength,
                            float bias, int steps) {
  float cos_max = fx_sphere_light_cos(s.p, c, r);
  vec3 axis = normalize(c - s.p);
  float ct = 1.0 - fx_rand() * (1.0 - cos_max), phi = 2.0 * FX_PI * fx_rand();
  float st = sqrt(max(1.0 - ct * ct, 0.0));
  vec3 l = fx_basis(axis) * vec3(st * cos(phi), st * sin(phi), ct);
  vec3 f = fx_pt_brdf_cos(s.n, -s.rd, l, albedo);
  if (f == vec3(0.0)) return vec3(0.0);
  // Distance to the sphere along l (the near root; from inside, the far one).
  vec3 oc = s.p - c;
  float b = dot(oc, l);
  float h = sqrt(max(b * b - dot(oc, oc) + r * r, 0.0));
  float dist = -b - h > 0.0 ? -b - h : -b + h;
  fx_shadow_exhausted = 0.0;  // out of steps is in shadow (core/pathtrace.glsl)
  float vis = fx_light_visibility(s, l, dist, shadows == 0 ? 0 : 1, bias, 1.0, steps);
  fx_shadow_exhausted = 1.0;
  float solid_angle = 2.0 * FX_PI * (1.0 - cos_max);
  return f * le * solid_angle * mix(1.0, vis, strength);
}

//--- instance
vec3 le = $color * $intensity;
if (fx_pt_active) return fx_sphere_light_sample(s, albedo, $position, $radius, le, $shadows, $shadow_strength, $bias, $shadow_steps) + @add(s, albedo);
// Direct: a Phong light of the irradiance it gives (radiance * solid angle, over pi as the path
// integrator's lights), soft shadows with Quilez's k = 1 / tan(the half-angle it covers).
vec3 to_light = $position - s.p;
float dist = length(to_light);
vec3 l = to_light / max(dist, 1e-9);
float cos_max = fx_sphere_light_cos(s.p, $position, $radius);
vec3 lcol = le * 2.0 * (1.0 - cos_max);
float k = cos_max / max(sqrt(max(1.0 - cos_max * cos_max, 0.0)), 1e-4);
float vis = fx_light_visibility(s, l, max(dist - $radius, 0.0), $shadows == 0 ? 0 : 2, $bias, k, $shadow_steps);
return fx_phong_term(s, albedo, l, lcol, 1.0, $specular, $shininess, vis, $shadow_strength) + @add(s, albedo);
