/* fxnode
{
  "name": "rotate",
  "category": "space",
  "output": "sdf",
  "bound": "fx_bound_about_origin(@in.bound)",
  "doc": "Rotates a field about an axis through the origin (evaluates the input at the inversely rotated point).",
  "inputs": [
    {"name": "in", "type": "sdf", "doc": "The field to rotate."}
  ],
  "params": [
    {"name": "axis", "type": "vec3", "default": [0.0, 1.0, 0.0], "fast_values": [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]], "min": -1.0, "max": 1.0, "doc": "Rotation axis (normalised here; must not be zero)."},
    {"name": "angle", "type": "float", "default": 45.0, "min": -360.0, "max": 360.0, "doc": "Rotation angle in degrees, right-handed about the axis."}
  ]
}
*/
//--- instance
// p * M is transpose(M) * p: the inverse rotation, so the field turns by +angle.
// The matrix is hoisted (the //--- hoist section): built once per pixel, not at every field evaluation.
return @in(p * $rotation);
//--- hoist
mat3 rotation = fx_rotation(normalize($axis), radians($angle));
