/* fxnode
{
  "name": "menger",
  "category": "fractal",
  "output": "sdf",
  "doc": "The Menger sponge as a folding IFS: abs, component sort, z = scale z - offset (scale - 1), z-plane fold, box estimate.",
  "params": [
    {"name": "scale", "type": "float", "default": 3.0, "min": 1.1, "max": 5.0, "doc": "Scale factor (3 for the true sponge)."},
    {"name": "offset", "type": "vec3", "default": [1.0, 1.0, 1.0], "min": -4.0, "max": 4.0, "doc": "IFS centre: where the corner cubes go."},
    {"name": "iterations", "type": "int", "default": 6, "min": 1, "max": 16, "loop": true, "doc": "Levels of holes."},
    {"name": "trap", "type": "enum", "options": ["axes", "point", "plane", "shell"], "default": "axes", "doc": "Orbit trap in the w channel: min r^2, or min distance to a point, a plane or a sphere shell (xyz: min |x|, |y|, |z|)."},
    {"name": "trap_shape", "type": "vec4", "default": [0.0, 0.0, 0.0, 1.0], "min": -8.0, "max": 8.0, "doc": "Trap shape: point xyz; plane normal xyz and offset w; shell centre xyz and radius w."}
  ]
}
*/
// The same arithmetic, in the same order, as iterate(abs_fold -> menger_fold -> scale_offset(ifs)
// -> plane_fold(normal 0 0 1, offset -0.5 offset.z (scale - 1))) with the box estimate of size 1.
Sdf fx_menger(vec3 p, float scale, vec3 offset, int iterations, int trap, vec4 shape) {
  FoldState s = fx_fold_begin(p, 0.0);
  float plane = -0.5 * offset.z * (scale - 1.0);
  vec4 terms = fx_scale_offset_terms(scale, 2, offset);  // out of the loop (nodes/core/folds.glsl)
  for (int i = 0; i < iterations; i++) {
    fx_fold_abs(s, vec3(1.0));
    fx_fold_menger(s);
    fx_fold_scale_offset(s, scale, 2, terms);
    fx_fold_plane(s, vec3(0.0, 0.0, 1.0), plane);
    s.trap = fx_trap_apply(s.trap, s.z, trap, shape);
  }
  return Sdf(fx_fold_de(s, 2, 1.0), s.trap);
}

//--- instance
return fx_menger(p, $scale, $offset, $iterations, $trap, $trap_shape);
