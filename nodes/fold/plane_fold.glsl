/* fxnode
{
  "name": "plane_fold",
  "category": "fold",
  "output": "fold",
  "doc": "Plane fold: reflects z across the plane dot(z, n) = offset when it lies on the plane's negative side.",
  "inputs": [
    {"name": "prev", "type": "fold", "optional": true, "doc": "The step that runs before this one (chain steps here)."}
  ],
  "params": [
    {"name": "normal", "type": "vec3", "default": [1.0, 0.0, 0.0], "fast_values": [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]], "min": -1.0, "max": 1.0, "doc": "Plane normal (normalised here; must not be zero); the kept side is where it points."},
    {"name": "offset", "type": "float", "default": 0.0, "min": -8.0, "max": 8.0, "doc": "Signed distance of the plane from the origin along the normal."}
  ]
}
*/
//--- instance
@prev(s);
// The unit normal is hoisted (the //--- hoist section): llvmpipe moves nothing out of a loop, so a
// normalize here ran in every iteration of every field evaluation while the normal is a uniform.
fx_fold_plane(s, $unit_normal, $offset);
//--- hoist
vec3 unit_normal = normalize($normal);
