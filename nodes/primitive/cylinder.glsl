/* fxnode
{
  "name": "cylinder",
  "category": "primitive",
  "output": "sdf",
  "bound": "vec4(0.0, 0.0, 0.0, length(vec2($radius, $half_height)))",
  "doc": "A capped cylinder along the y axis: exact distance.",
  "params": [
    {"name": "radius", "type": "float", "default": 0.5, "min": 0.001, "max": 100.0, "doc": "Radius."},
    {"name": "half_height", "type": "float", "default": 0.75, "min": 0.001, "max": 100.0, "doc": "Half its length along y."}
  ]
}
*/
//--- instance
vec2 d = abs(vec2(length(p.xz), p.y)) - vec2($radius, $half_height);
return Sdf(min(max(d.x, d.y), 0.0) + length(max(d, 0.0)), fx_trap_update(fx_trap_init(), p));
