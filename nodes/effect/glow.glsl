/* fxnode
{
  "name": "glow",
  "category": "effect",
  "output": "effect",
  "doc": "Glow from the step count (report 3.5.7): rays that missed after many steps passed near the surface and take the glow colour.",
  "inputs": [
    {"name": "prev", "type": "effect", "optional": true, "doc": "The effect applied before this one (chain effects here)."}
  ],
  "params": [
    {"name": "color", "type": "color", "default": [1.0, 0.6, 0.25], "min": 0.0, "max": 1.0, "doc": "Glow colour."},
    {"name": "strength", "type": "float", "default": 1.5, "min": 0.0, "max": 16.0, "doc": "Glow intensity."},
    {"name": "exponent", "type": "float", "default": 2.0, "min": 0.1, "max": 16.0, "doc": "Falloff: higher keeps the glow tighter to the surface."},
    {"name": "on_hits", "type": "bool", "default": false, "doc": "Also add glow on surface pixels."}
  ]
}
*/
//--- instance
vec3 c = @prev(col, s);
if (s.hit && !$on_hits) return c;
float g = clamp($strength * pow(clamp(s.steps, 0.0, 1.0), $exponent), 0.0, 1.0);
return mix(c, $color, g);
