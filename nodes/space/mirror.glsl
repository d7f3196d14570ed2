/* fxnode
{
  "name": "mirror",
  "category": "space",
  "output": "sdf",
  "bound": "fx_bound_about_origin(fx_bound_translate(@in.bound, $offset))",
  "doc": "Mirrors space across the chosen coordinate planes (abs), so one octant is copied to the others.",
  "inputs": [
    {"name": "in", "type": "sdf", "doc": "The field to mirror."}
  ],
  "params": [
    {"name": "x", "type": "bool", "default": true, "doc": "Mirror across x = 0."},
    {"name": "y", "type": "bool", "default": false, "doc": "Mirror across y = 0."},
    {"name": "z", "type": "bool", "default": false, "doc": "Mirror across z = 0."},
    {"name": "offset", "type": "vec3", "default": [0.0, 0.0, 0.0], "min": -100.0, "max": 100.0, "doc": "Shift applied after mirroring (moves the copies apart)."}
  ]
}
*/
//--- instance
vec3 q = p;
if ($x) q.x = abs(q.x);
if ($y) q.y = abs(q.y);
if ($z) q.z = abs(q.z);
return @in(q - $offset);
