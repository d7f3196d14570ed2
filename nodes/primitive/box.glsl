/* fxnode
{
  "name": "box",
  "category": "primitive",
  "output": "sdf",
  "bound": "vec4(0.0, 0.0, 0.0, length($size))",
  "doc": "An axis-aligned box about the origin: exact distance.",
  "params": [
    {"name": "size", "type": "vec3", "default": [0.5, 0.5, 0.5], "min": 0.001, "max": 100.0, "doc": "Half extents along x, y and z."}
  ]
}
*/
Sdf fx_box(vec3 p, vec3 b) {
  vec3 q = abs(p) - b;
  return Sdf(length(max(q, 0.0)) + min(max(q.x, max(q.y, q.z)), 0.0), fx_trap_update(fx_trap_init(), p));
}

//--- instance
return fx_box(p, $size);
