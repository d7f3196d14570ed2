/* fxnode
{
  "name": "kifs",
  "category": "fractal",
  "output": "sdf",
  "doc": "A kaleidoscopic IFS (Knighty): tetrahedral, octahedral or icosahedral folds with rotations, z = scale z - offset (scale - 1).",
  "params": [
    {"name": "symmetry", "type": "enum", "options": ["tetrahedral", "octahedral", "icosahedral"], "default": "octahedral", "doc": "The mirror group folded by each iteration."},
    {"name": "scale", "type": "float", "default": 2.0, "min": 1.1, "max": 4.0, "doc": "Scale factor."},
    {"name": "offset", "type": "vec3", "default": [1.0, 1.0, 1.0], "min": -4.0, "max": 4.0, "doc": "IFS centre (icosahedral looks best near 0.85, 0.53, 0)."},
    {"name": "iterations", "type": "int", "default": 12, "min": 1, "max": 250, "loop": true, "doc": "Iterations."},
    {"name": "rotation1_axis", "type": "vec3", "default": [1.0, 1.0, 0.0], "fast_values": [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]], "min": -1.0, "max": 1.0, "doc": "Axis of the rotation before each fold."},
    {"name": "rotation1_angle", "type": "float", "default": 0.0, "min": -180.0, "max": 180.0, "doc": "Rotation before each fold, degrees."},
    {"name": "rotation2_axis", "type": "vec3", "default": [0.0, 0.0, 1.0], "fast_values": [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]], "min": -1.0, "max": 1.0, "doc": "Axis of the rotation after each scale."},
    {"name": "rotation2_angle", "type": "float", "default": 10.0, "min": -180.0, "max": 180.0, "doc": "Rotation after each scale, degrees."},
    {"name": "estimate", "type": "enum", "options": ["linear", "tetra", "box"], "default": "linear", "doc": "End shape: the point cloud (|z|/dr), tetrahedra or boxes of size 1."},
    {"name": "trap", "type": "enum", "options": ["axes", "point", "plane", "shell"], "default": "axes", "doc": "Orbit trap in the w channel: min r^2, or min distance to a point, a plane or a sphere shell (xyz: min |x|, |y|, |z|)."},
    {"name": "trap_shape", "type": "vec4", "default": [0.0, 0.0, 0.0, 1.0], "min": -8.0, "max": 8.0, "doc": "Trap shape: point xyz; plane normal xyz and offset w; shell centre xyz and radius w."}
  ]
}
*/
Sdf fx_kifs(vec3 p, int sym, float scale, vec3 offset, int iterations, mat3 m1, mat3 m2, int est,
            int trap, vec4 shape) {
  FoldState s = fx_fold_begin(p, 0.0);
  vec4 terms = fx_scale_offset_terms(scale, 2, offset);  // out of the loop (nodes/core/folds.glsl)
  for (int i = 0; i < iterations; i++) {
    fx_fold_rotate(s, m1);
    if (sym == 0) fx_fold_sierpinski(s);
    else if (sym == 1) { fx_fold_abs(s, vec3(1.0)); fx_fold_menger(s); }
    else fx_fold_icosahedral(s);
    fx_fold_scale_offset(s, scale, 2, terms);
    fx_fold_rotate(s, m2);
    s.trap = fx_trap_apply(s.trap, s.z, trap, shape);
    if (dot(s.z, s.z) > 1e4) break;
  }
  int mode = est == 0 ? 0 : (est == 1 ? 3 : 2);
  return Sdf(fx_fold_de(s, mode, 1.0), s.trap);
}

//--- instance
// The matrices are hoisted (the //--- hoist section): built once per pixel, not at every field
// evaluation.
return fx_kifs(p, $symmetry, $scale, $offset, $iterations, $rotation1, $rotation2, $estimate, $trap, $trap_shape);
//--- hoist
mat3 rotation1 = fx_rotation(normalize($rotation1_axis), radians($rotation1_angle));
mat3 rotation2 = fx_rotation(normalize($rotation2_axis), radians($rotation2_angle));
