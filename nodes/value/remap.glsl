/* fxnode
{
  "name": "remap",
  "category": "value",
  "output": "float",
  "doc": "Maps x from one range onto another (optionally clamped): e.g. a -1..1 sine onto power 6..10.",
  "params": [
    {"name": "x", "type": "float", "default": 0.0, "min": -10000.0, "max": 10000.0, "doc": "The input."},
    {"name": "in_min", "type": "float", "default": -1.0, "min": -10000.0, "max": 10000.0, "doc": "Input value mapped to out_min."},
    {"name": "in_max", "type": "float", "default": 1.0, "min": -10000.0, "max": 10000.0, "doc": "Input value mapped to out_max."},
    {"name": "out_min", "type": "float", "default": 0.0, "min": -10000.0, "max": 10000.0, "doc": "Output at in_min."},
    {"name": "out_max", "type": "float", "default": 1.0, "min": -10000.0, "max": 10000.0, "doc": "Output at in_max."},
    {"name": "clamped", "type": "bool", "default": true, "doc": "Keep the output inside the output range."}
  ]
}
*/
//--- instance
float u = ($x - $in_min) / ($in_max - $in_min);
if ($clamped) u = clamp(u, 0.0, 1.0);
return mix($out_min, $out_max, u);
