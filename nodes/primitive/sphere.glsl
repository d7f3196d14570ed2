/* fxnode
{
  "name": "sphere",
  "category": "primitive",
  "output": "sdf",
  "bound": "vec4(0.0, 0.0, 0.0, $radius)",
  "doc": "A sphere of the given radius about the origin: exact distance.",
  "params": [
    {"name": "radius", "type": "float", "default": 1.0, "min": 0.001, "max": 100.0, "doc": "Radius."}
  ]
}
*/
//--- instance
return Sdf(length(p) - $radius, fx_trap_update(fx_trap_init(), p));
