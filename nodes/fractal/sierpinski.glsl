/* fxnode
{
  "name": "sierpinski",
  "category": "fractal",
  "output": "sdf",
  "doc": "The Sierpinski tetrahedron as a folding IFS: tetrahedral fold, optional rotation, z = scale z - offset (scale - 1); linear estimate.",
  "params": [
    {"name": "scale", "type": "float", "default": 2.0, "min": 1.1, "max": 4.0, "doc": "Scale factor (the seed: 2)."},
    {"name": "offset", "type": "vec3", "default": [1.0, 1.0, 1.0], "min": -4.0, "max": 4.0, "doc": "IFS centre: a vertex of the tetrahedron."},
    {"name": "iterations", "type": "int", "default": 20, "min": 1, "max": 250, "loop": true, "doc": "Iterations (the seed: 20)."},
    {"name": "bailout", "type": "float", "default": 0.0, "fast_values": [0.0], "min": 0.0, "max": 1000.0, "doc": "Stop once |z| exceeds this (0: never)."},
    {"name": "rotation_axis", "type": "vec3", "default": [0.0, 0.0, 1.0], "fast_values": [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]], "min": -1.0, "max": 1.0, "doc": "Axis of the optional rotation after each fold."},
    {"name": "rotation_angle", "type": "float", "default": 0.0, "fast_values": [0.0], "min": -180.0, "max": 180.0, "doc": "Rotation per iteration in degrees (0: none, the plain tetrahedron)."},
    {"name": "trap", "type": "enum", "options": ["axes", "point", "plane", "shell"], "default": "axes", "doc": "Orbit trap in the w channel: min r^2, or min distance to a point, a plane or a sphere shell (xyz: min |x|, |y|, |z|)."},
    {"name": "trap_shape", "type": "vec4", "default": [0.0, 0.0, 0.0, 1.0], "min": -8.0, "max": 8.0, "doc": "Trap shape: point xyz; plane normal xyz and offset w; shell centre xyz and radius w."}
  ]
}
*/
// The same arithmetic, in the same order, as iterate(sierpinski_fold [-> rotate_fold] ->
// scale_offset(ifs)) with the linear estimate; the rotation only runs when its angle is not 0.
// One iteration; returns true when z escaped. `turn` is a constant at each call below.
bool fx_sierpinski_step(inout FoldState s, float scale, vec4 terms, mat3 m, bool turn, float bail2, int trap,
                        vec4 shape) {
  fx_fold_sierpinski(s);
  if (turn) fx_fold_rotate(s, m);
  fx_fold_scale_offset(s, scale, 2, terms);
  s.trap = fx_trap_apply(s.trap, s.z, trap, shape);
  return bail2 > 0.0 && dot(s.z, s.z) + s.w * s.w > bail2;
}
Sdf fx_sierpinski(vec3 p, float scale, vec3 offset, int iterations, float bailout, mat3 m,
                  float angle, int trap, vec4 shape) {
  FoldState s = fx_fold_begin(p, 0.0);
  float bail2 = bailout * bailout;
  vec4 terms = fx_scale_offset_terms(scale, 2, offset);  // out of the loop (nodes/core/folds.glsl)
  // The angle's test is outside the loops, one loop per case: llvmpipe runs both sides of a test
  // on a uniform, so inside the loop the rotation ran in every iteration while the angle is 0
  // (the viewer's uniform program); the loop no pixel takes ends after one masked pass.
  if (angle != 0.0) {
    for (int i = 0; i < iterations; i++)
      if (fx_sierpinski_step(s, scale, terms, m, true, bail2, trap, shape)) break;
  } else {
    for (int i = 0; i < iterations; i++)
      if (fx_sierpinski_step(s, scale, terms, m, false, bail2, trap, shape)) break;
  }
  return Sdf(fx_fold_de(s, 0, 1.0), s.trap);
}

//--- instance
// The rotation matrix is hoisted (the //--- hoist section): built once per pixel, not at every
// field evaluation.
return fx_sierpinski(p, $scale, $offset, $iterations, $bailout, $rotation, $rotation_angle, $trap, $trap_shape);
//--- hoist
mat3 rotation = fx_rotation(normalize($rotation_axis), radians($rotation_angle));
