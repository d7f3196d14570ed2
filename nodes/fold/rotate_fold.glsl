/* fxnode
{
  "name": "rotate_fold",
  "category": "fold",
  "output": "fold",
  "doc": "Rotation step: turns z about an axis each iteration (the twist in Marble Marcher style and KIFS chains).",
  "inputs": [
    {"name": "prev", "type": "fold", "optional": true, "doc": "The step that runs before this one (chain steps here)."}
  ],
  "params": [
    {"name": "axis", "type": "vec3", "default": [0.0, 0.0, 1.0], "fast_values": [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]], "min": -1.0, "max": 1.0, "doc": "Rotation axis (normalised here; must not be zero)."},
    {"name": "angle", "type": "float", "default": 15.0, "min": -180.0, "max": 180.0, "doc": "Rotation per iteration in degrees."}
  ]
}
*/
//--- instance
@prev(s);
// The matrix is hoisted (the //--- hoist section): built once per pixel, not in every iteration
// of every field evaluation.
fx_fold_rotate(s, $rotation);
//--- hoist
mat3 rotation = fx_rotation(normalize($axis), radians($angle));
