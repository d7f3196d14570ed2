/* fxnode
{
  "name": "directional_light",
  "category": "light",
  "output": "light",
  "doc": "A Phong sun: light from one direction (diffuse + specular + ambient) with a hard or soft shadow ray. Path integrator: irradiance pi * colour * intensity, BRDF of the render node's material, hard shadow ray; ambient, diffuse, specular, shininess and softness unused.",
  "inputs": [
    {"name": "add", "type": "light", "optional": true, "doc": "Another light added to this one (chain lights here)."}
  ],
  "params": [
    {"name": "direction", "type": "vec3", "default": [0.6, 0.7, -0.4], "min": -1.0, "max": 1.0, "doc": "Direction towards the light (normalised here; must not be zero)."},
    {"name": "color", "type": "color", "default": [1.0, 0.95, 0.85], "min": 0.0, "max": 1.0, "doc": "Light colour."},
    {"name": "intensity", "type": "float", "default": 1.0, "min": 0.0, "max": 16.0, "doc": "Scale of the light colour."},
    {"name": "ambient", "type": "float", "default": 0.1, "min": 0.0, "max": 1.0, "doc": "Unshadowed ambient term times the albedo."},
    {"name": "diffuse", "type": "float", "default": 1.0, "min": 0.0, "max": 4.0, "doc": "Scale of n.l before clamping."},
    {"name": "specular", "type": "float", "default": 0.3, "min": 0.0, "max": 4.0, "doc": "Strength of the Blinn-Phong highlight."},
    {"name": "shininess", "type": "float", "default": 32.0, "min": 1.0, "max": 512.0, "doc": "Highlight exponent."},
    {"name": "shadows", "type": "enum", "options": ["none", "hard", "soft"], "default": "soft", "doc": "Shadow ray: none, hard or a soft penumbra."},
    {"name": "shadow_strength", "type": "float", "default": 0.8, "min": 0.0, "max": 1.0, "doc": "How much of the direct light a shadow removes."},
    {"name": "softness", "type": "float", "default": 16.0, "min": 1.0, "max": 128.0, "doc": "Soft shadows only: penumbra hardness k (larger is sharper)."},
    {"name": "shadow_distance", "type": "float", "default": 20.0, "min": 0.01, "max": 1000.0, "doc": "How far a shadow ray looks for occluders."},
    {"name": "shadow_steps", "type": "int", "default": 96, "min": 1, "max": 512, "doc": "Most march steps of a shadow ray."},
    {"name": "bias", "type": "float", "default": 0.002, "min": 0.000001, "max": 1.0, "doc": "How far off the surface the shadow ray starts."}
  ]
}
*/
//--- instance
vec3 l = normalize($direction);
if (fx_pt_active) return fx_pt_light(s, albedo, l, $shadow_distance, $color * $intensity, $shadows, $shadow_strength, $bias, $shadow_steps) + @add(s, albedo);
float vis = fx_light_visibility(s, l, $shadow_distance, $shadows, $bias, $softness, $shadow_steps);
vec3 lcol = $color * $intensity;
vec3 col = albedo * $ambient + fx_phong_term(s, albedo, l, lcol, $diffuse, $specular, $shininess, vis, $shadow_strength);
return col + @add(s, albedo);
