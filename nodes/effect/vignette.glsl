/* fxnode
{
  "name": "vignette",
  "category": "effect",
  "output": "effect",
  "doc": "Darkens the image towards its corners.",
  "inputs": [
    {"name": "prev", "type": "effect", "optional": true, "doc": "The effect applied before this one (chain effects here)."}
  ],
  "params": [
    {"name": "strength", "type": "float", "default": 0.35, "min": 0.0, "max": 2.0, "doc": "Darkening at the corners."},
    {"name": "radius", "type": "float", "default": 1.2, "min": 0.1, "max": 4.0, "doc": "Distance from the centre (short-axis units) where it is complete."}
  ]
}
*/
//--- instance
vec3 c = @prev(col, s);
float v = smoothstep(0.0, $radius, length(s.uv) * 0.7);
return c * (1.0 - $strength * v * v);
