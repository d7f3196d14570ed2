/* fxnode
{
  "name": "mix_float",
  "category": "value",
  "output": "float",
  "doc": "Linear blend a + (b - a) t of two numbers.",
  "params": [
    {"name": "a", "type": "float", "default": 0.0, "min": -10000.0, "max": 10000.0, "doc": "Value at t = 0."},
    {"name": "b", "type": "float", "default": 1.0, "min": -10000.0, "max": 10000.0, "doc": "Value at t = 1."},
    {"name": "t", "type": "float", "default": 0.5, "min": -10.0, "max": 10.0, "doc": "Blend factor (not clamped)."}
  ]
}
*/
//--- instance
return mix($a, $b, $t);
