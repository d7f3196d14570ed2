/* fxnode
{
  "name": "rounded_box",
  "category": "primitive",
  "output": "sdf",
  "bound": "vec4(0.0, 0.0, 0.0, length($size))",
  "doc": "A box with rounded edges about the origin: exact distance.",
  "params": [
    {"name": "size", "type": "vec3", "default": [0.5, 0.5, 0.5], "min": 0.001, "max": 100.0, "doc": "Half extents, rounding included."},
    {"name": "radius", "type": "float", "default": 0.1, "min": 0.0, "max": 10.0, "doc": "Edge radius (at most the smallest half extent)."}
  ]
}
*/
//--- instance
vec3 q = abs(p) - $size + vec3($radius);
return Sdf(length(max(q, 0.0)) + min(max(q.x, max(q.y, q.z)), 0.0) - $radius, fx_trap_update(fx_trap_init(), p));
