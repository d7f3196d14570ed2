/* fxnode
{
  "name": "volumetric_fog",
  "category": "effect",
  "output": "effect",
  "doc": "Single-scattering fog lit by one light with its shadows (light shafts): the ray to the hit is marched in steps, each with a shadow ray to the light. Match its light to the scene's light node.",
  "inputs": [
    {"name": "prev", "type": "effect", "optional": true, "doc": "The effect applied before this one (chain effects here)."}
  ],
  "params": [
    {"name": "density", "type": "float", "default": 0.15, "min": 0.0, "max": 100.0, "soft_min": 0.0, "soft_max": 2.0, "doc": "Extinction per unit of distance (all of it scatters)."},
    {"name": "color", "type": "color", "default": [1.0, 1.0, 1.0], "min": 0.0, "max": 1.0, "doc": "Scattering albedo of the fog (tints the shafts)."},
    {"name": "light", "type": "enum", "options": ["directional", "point"], "default": "directional", "doc": "The light it scatters: a sun from `direction` or a point at `position`."},
    {"name": "direction", "type": "vec3", "default": [0.6, 0.7, -0.4], "min": -1.0, "max": 1.0, "doc": "Directional light: direction towards the light (normalised here)."},
    {"name": "position", "type": "vec3", "default": [10.0, 10.0, -10.0], "min": -1000.0, "max": 1000.0, "doc": "Point light: where it is."},
    {"name": "light_color", "type": "color", "default": [1.0, 0.95, 0.85], "min": 0.0, "max": 1.0, "doc": "Light colour."},
    {"name": "intensity", "type": "float", "default": 1.0, "min": 0.0, "max": 64.0, "doc": "Scale of the light colour."},
    {"name": "ambient", "type": "color", "default": [0.05, 0.06, 0.08], "min": 0.0, "max": 1.0, "doc": "Unshadowed light the fog scatters from everywhere (keeps shadowed fog from going black)."},
    {"name": "anisotropy", "type": "float", "default": 0.3, "min": -0.95, "max": 0.95, "doc": "Henyey-Greenstein g: > 0 scatters forward (bright looking towards the light), 0 evenly."},
    {"name": "distance", "type": "float", "default": 20.0, "min": 0.01, "max": 10000.0, "scale": "log", "doc": "How far along the ray there is fog (rays that miss march this far)."},
    {"name": "steps", "type": "int", "default": 24, "min": 1, "max": 256, "doc": "March steps along the ray (each jittered per pixel and sample, so they converge)."},
    {"name": "shadow_steps", "type": "int", "default": 48, "min": 1, "max": 512, "doc": "Most march steps of each shadow ray."},
    {"name": "shadow_epsilon", "type": "float", "default": 0.001, "min": 0.000001, "max": 1.0, "scale": "log", "doc": "A shadow ray is blocked where the field falls below this."}
  ]
}
*/
// Henyey-Greenstein phase function times 4 pi (so that g = 0 gives 1): cos_t is the cosine
// between the light's travel and the scattered direction.
float fx_hg_phase(float cos_t, float g) {
  float k = 1.0 + g * g - 2.0 * g * cos_t;
  return (1.0 - g * g) / (k * sqrt(k));
}

//--- instance
vec3 c = @prev(col, s);
float tmax = s.hit ? min(s.t, $distance) : $distance;
float dt = tmax / float($steps);
float sigma = $density;
float step_t = exp(-sigma * dt);
vec3 lcol = $light_color * $intensity;
vec3 inscatter = vec3(0.0);
float transmittance = 1.0;
// One random offset for all steps (stratified along the ray), new each pixel and sample.
float jitter = fx_rand();
for (int i = 0; i < $steps; i++) {
  vec3 p = s.ro + s.rd * ((float(i) + jitter) * dt);
  vec3 l = $light == 0 ? $unit_direction : normalize($position - p);  // hoisted: not once per step
  float reach = $light == 0 ? FX_FAR : length($position - p);
  float tm = min(reach, fx_scene_bounds(p, l).y);
  fx_shadow_exhausted = 0.0;  // out of steps is in shadow (core/pathtrace.glsl)
  float vis = tm > 0.0 ? fx_shadow_hard(p, l, tm, $shadow_epsilon, $shadow_steps) : 1.0;
  fx_shadow_exhausted = 1.0;
  // Light scattered towards the eye in this step, attenuated on the way there: the exact
  // integral of sigma * exp(-sigma x) over the step is 1 - step_t.
  vec3 scattered = lcol * vis * fx_hg_phase(dot(l, s.rd), $anisotropy) + $ambient;
  inscatter += transmittance * (1.0 - step_t) * $color * scattered;
  transmittance *= step_t;
}
return c * transmittance + inscatter;
//--- hoist
vec3 unit_direction = normalize($direction);
