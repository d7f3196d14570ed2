/* fxnode
{
  "name": "mandelbox",
  "category": "fractal",
  "output": "sdf",
  "bound": "vec4(0.0, 0.0, 0.0, fx_mandelbox_bound($scale, $fixed_radius2, $fold_limit))",
  "doc": "The Mandelbox (Lowe): box fold, sphere fold, z = scale z + p, with the linear estimate |z|/|dr|.",
  "params": [
    {"name": "scale", "type": "float", "default": 2.8, "min": -4.0, "max": 4.0, "doc": "Scale factor (the seed: 2.8; classic 2 or -1.5)."},
    {"name": "min_radius2", "type": "float", "default": 0.25, "min": 0.0001, "max": 4.0, "doc": "Squared inner radius of the sphere fold."},
    {"name": "fixed_radius2", "type": "float", "default": 1.0, "min": 0.0001, "max": 8.0, "doc": "Squared outer radius of the sphere fold."},
    {"name": "fold_limit", "type": "float", "default": 1.0, "min": 0.01, "max": 4.0, "doc": "Box-fold limit."},
    {"name": "iterations", "type": "int", "default": 12, "min": 1, "max": 250, "doc": "Iterations of the formula."},
    {"name": "bailout", "type": "float", "default": 0.0, "fast_values": [0.0], "min": 0.0, "max": 1000.0, "doc": "Stop once |z| exceeds this (0: never)."},
    {"name": "trap", "type": "enum", "options": ["axes", "point", "plane", "shell"], "default": "axes", "doc": "Orbit trap in the w channel: min r^2, or min distance to a point, a plane or a sphere shell (xyz: min |x|, |y|, |z|)."},
    {"name": "trap_shape", "type": "vec4", "default": [0.0, 0.0, 0.0, 1.0], "min": -8.0, "max": 8.0, "doc": "Trap shape: point xyz; plane normal xyz and offset w; shell centre xyz and radius w."}
  ]
}
*/
// The same arithmetic, in the same order, as iterate(box_fold -> sphere_fold -> scale_offset).
Sdf fx_mandelbox(vec3 p, float scale, float min_r2, float fixed_r2, float limit, int iterations,
                 float bailout, int trap, vec4 shape) {
  FoldState s = fx_fold_begin(p, 0.0);
  float bail2 = bailout * bailout;
  float inner = fixed_r2 / min_r2;  // out of the loop (nodes/core/folds.glsl, the sphere fold)
  vec4 terms = fx_scale_offset_terms(scale, 0, vec3(0.0));
  for (int i = 0; i < iterations; i++) {
    fx_fold_box(s, limit);
    fx_fold_sphere(s, min_r2, fixed_r2, inner);
    fx_fold_scale_offset(s, scale, 0, terms);
    s.trap = fx_trap_apply(s.trap, s.z, trap, shape);
    if (bail2 > 0.0 && dot(s.z, s.z) + s.w * s.w > bail2) break;
  }
  return Sdf(fx_fold_de(s, 0, 1.0), s.trap);
}

// Its bound ("bound" above), fx_mandelbox_bound, is in nodes/core/folds.glsl: iterate gives the
// same sphere to the same chain built from fold steps.

//--- instance
return fx_mandelbox(p, $scale, $min_radius2, $fixed_radius2, $fold_limit, $iterations, $bailout, $trap, $trap_shape);
