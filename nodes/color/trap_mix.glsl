/* fxnode
{
  "name": "trap_mix",
  "category": "color",
  "output": "color",
  "doc": "Mixes two colours by a weighted sum of the orbit-trap channels.",
  "params": [
    {"name": "weights", "type": "vec4", "default": [0.0, 1.0, 0.0, 0.5], "min": -10.0, "max": 10.0, "doc": "Weights of trap channels x, y, z, w in the mix factor."},
    {"name": "offset", "type": "float", "default": 0.0, "min": -10.0, "max": 10.0, "doc": "Added to the weighted sum."},
    {"name": "color_a", "type": "color", "default": [0.15, 0.1, 0.3], "min": 0.0, "max": 1.0, "doc": "Colour where the factor is 0."},
    {"name": "color_b", "type": "color", "default": [1.0, 0.7, 0.3], "min": 0.0, "max": 1.0, "doc": "Colour where the factor is 1."}
  ]
}
*/
//--- instance
float t = clamp(dot($weights, min(s.trap, vec4(1e4))) + $offset, 0.0, 1.0);
return mix($color_a, $color_b, t);
