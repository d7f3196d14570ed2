/* fxnode
{
  "name": "torus",
  "category": "primitive",
  "output": "sdf",
  "bound": "vec4(0.0, 0.0, 0.0, $major_radius + $minor_radius)",
  "doc": "A torus about the y axis: exact distance.",
  "params": [
    {"name": "major_radius", "type": "float", "default": 0.8, "min": 0.001, "max": 100.0, "doc": "Radius of the ring's centre line."},
    {"name": "minor_radius", "type": "float", "default": 0.25, "min": 0.001, "max": 100.0, "doc": "Radius of the tube."}
  ]
}
*/
//--- instance
vec2 q = vec2(length(p.xz) - $major_radius, p.y);
return Sdf(length(q) - $minor_radius, fx_trap_update(fx_trap_init(), p));
