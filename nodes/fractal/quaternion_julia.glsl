/* fxnode
{
  "name": "quaternion_julia",
  "category": "fractal",
  "output": "sdf",
  "bound": "vec4(0.0, 0.0, 0.0, fx_quaternion_julia_bound($c))",
  "doc": "A quaternion Julia set q = q^2 + c, sliced at a fixed w, with the estimate 0.25 sqrt(|q|^2/md2) ln |q|^2.",
  "params": [
    {"name": "c", "type": "vec4", "default": [0.3, 0.3, 0.3, 0.3], "min": -2.0, "max": 2.0, "doc": "The Julia constant (the seed: 0.3 in all four components)."},
    {"name": "iterations", "type": "int", "default": 11, "min": 1, "max": 250, "loop": true, "doc": "Iterations of the formula."},
    {"name": "w", "type": "float", "default": 0.0, "min": -2.0, "max": 2.0, "doc": "The w slice: the fourth component of every starting point."},
    {"name": "bailout", "type": "float", "default": 4.0, "min": 2.0, "max": 64.0, "doc": "Escape when |q|^2 exceeds this."},
    {"name": "trap", "type": "enum", "options": ["axes", "point", "plane", "shell"], "default": "axes", "doc": "Orbit trap in the w channel: min r^2, or min distance to a point, a plane or a sphere shell (xyz: min |x|, |y|, |z|)."},
    {"name": "trap_shape", "type": "vec4", "default": [0.0, 0.0, 0.0, 1.0], "min": -8.0, "max": 8.0, "doc": "Trap shape: point xyz; plane normal xyz and offset w; shell centre xyz and radius w."}
  ]
}
*/
Sdf fx_quaternion_julia(vec3 p, vec4 c, int iterations, float w, float bailout, int trap, vec4 shape) {
  vec4 q = vec4(p, w);
  float md2 = 1.0;
  float mq2 = dot(q, q);
  vec4 tr = fx_trap_init();
  for (int i = 0; i < iterations; i++) {
    md2 *= 4.0 * mq2;
    q = vec4(q.x * q.x - dot(q.yzw, q.yzw), 2.0 * q.x * q.yzw) + c;
    tr = fx_trap_apply(tr, q.xyz, trap, shape);
    mq2 = dot(q, q);
    if (mq2 > bailout) break;
  }
  return Sdf(0.25 * sqrt(mq2 / md2) * log(max(mq2, 1e-12)), tr);
}

// The scene bound ("bound" above): once |q| > R = (1 + sqrt(1 + 4 |c|)) / 2, |q^2 + c| > |q| and
// the orbit escapes, so the set lies inside R (for every w slice); 5% more holds the surface of
// finitely many iterations.
float fx_quaternion_julia_bound(vec4 c) { return 1.05 * 0.5 * (1.0 + sqrt(1.0 + 4.0 * length(c))) + 0.02; }

//--- instance
return fx_quaternion_julia(p, $c, $iterations, $w, $bailout, $trap, $trap_shape);
