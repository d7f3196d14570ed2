/* fxnode
{
  "name": "step_ao",
  "category": "effect",
  "output": "effect",
  "doc": "Step-count ambient occlusion: hits that took many march steps lie in crevices and are darkened.",
  "inputs": [
    {"name": "prev", "type": "effect", "optional": true, "doc": "The effect applied before this one (chain effects here)."}
  ],
  "params": [
    {"name": "strength", "type": "float", "default": 1.0, "min": 0.0, "max": 4.0, "doc": "How dark the most-stepped hits get."},
    {"name": "exponent", "type": "float", "default": 0.8, "min": 0.1, "max": 8.0, "doc": "Falloff of the darkening with the step fraction."}
  ]
}
*/
//--- instance
vec3 c = @prev(col, s);
if (!s.hit) return c;
return c * clamp(1.0 - $strength * pow(clamp(s.steps, 0.0, 1.0), $exponent), 0.0, 1.0);
