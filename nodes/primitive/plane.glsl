/* fxnode
{
  "name": "plane",
  "category": "primitive",
  "output": "sdf",
  "doc": "An infinite plane (a floor): signed distance to dot(p, n) = height, solid below.",
  "params": [
    {"name": "normal", "type": "vec3", "default": [0.0, 1.0, 0.0], "fast_values": [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]], "min": -1.0, "max": 1.0, "doc": "Direction the plane faces (normalised here; must not be zero)."},
    {"name": "height", "type": "float", "default": -1.0, "min": -100.0, "max": 100.0, "doc": "Offset of the plane from the origin along its normal."}
  ]
}
*/
//--- instance
// The unit normal is hoisted (the //--- hoist section): computed once per pixel, not at every
// field evaluation of the march.
return Sdf(dot(p, $unit_normal) - $height, fx_trap_update(fx_trap_init(), p));
//--- hoist
vec3 unit_normal = normalize($normal);
