/* fxnode
{
  "name": "ambient_light",
  "category": "light",
  "output": "light",
  "doc": "Hemisphere ambient light: sky colour on faces that look up, ground colour on faces that look down. Path integrator: none (the background lights the scene instead).",
  "inputs": [
    {"name": "add", "type": "light", "optional": true, "doc": "Another light added to this one (chain lights here)."}
  ],
  "params": [
    {"name": "sky", "type": "color", "default": [0.35, 0.45, 0.6], "min": 0.0, "max": 1.0, "doc": "Light from above."},
    {"name": "ground", "type": "color", "default": [0.15, 0.12, 0.1], "min": 0.0, "max": 1.0, "doc": "Light from below."},
    {"name": "intensity", "type": "float", "default": 0.5, "min": 0.0, "max": 8.0, "doc": "Overall strength."}
  ]
}
*/
//--- instance
// The path integrator's sky is the background itself: a fake ambient term would light twice.
if (fx_pt_active) return @add(s, albedo);
vec3 amb = mix($ground, $sky, 0.5 + 0.5 * s.n.y) * $intensity;
return albedo * amb + @add(s, albedo);
