/* fxnode
{
  "name": "mix_vec3",
  "category": "value",
  "output": "vec3",
  "doc": "Linear blend of two vectors, e.g. a camera moving between two places.",
  "params": [
    {"name": "a", "type": "vec3", "default": [0.0, 0.0, -3.0], "min": -10000.0, "max": 10000.0, "doc": "Value at t = 0."},
    {"name": "b", "type": "vec3", "default": [0.0, 0.0, -1.5], "min": -10000.0, "max": 10000.0, "doc": "Value at t = 1."},
    {"name": "t", "type": "float", "default": 0.5, "min": -10.0, "max": 10.0, "doc": "Blend factor (not clamped)."}
  ]
}
*/
//--- instance
return mix($a, $b, $t);
