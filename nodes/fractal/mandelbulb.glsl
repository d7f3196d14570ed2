/* fxnode
{
  "name": "mandelbulb",
  "category": "fractal",
  "output": "sdf",
  "bound": "vec4(0.0, 0.0, 0.0, fx_mandelbulb_bound($power, $bailout))",
  "doc": "The Mandelbulb (White, Nylander): the power-n triplex iteration z = z^n + p with its log distance estimate.",
  "params": [
    {"name": "power", "type": "float", "default": 8.0, "fast_values": [8.0], "min": 1.0, "max": 16.0, "doc": "Exponent of the triplex power; 8 is the classic bulb."},
    {"name": "iterations", "type": "int", "default": 10, "min": 1, "max": 250, "loop": true, "doc": "Iterations of the formula."},
    {"name": "bailout", "type": "float", "default": 2.0, "min": 1.0, "max": 16.0, "doc": "Escape radius."},
    {"name": "trap", "type": "enum", "options": ["axes", "point", "plane", "shell"], "default": "axes", "doc": "Orbit trap in the w channel: min r^2, or min distance to a point, a plane or a sphere shell (xyz: min |x|, |y|, |z|)."},
    {"name": "trap_shape", "type": "vec4", "default": [0.0, 0.0, 0.0, 1.0], "min": -8.0, "max": 8.0, "doc": "Trap shape: point xyz; plane normal xyz and offset w; shell centre xyz and radius w."}
  ]
}
*/
Sdf fx_mandelbulb(vec3 p, float power, int iterations, float bailout, int trap_mode, vec4 shape) {
  vec3 z = p;
  float dr = 1.0;
  float r = length(z);
  vec4 trap = fx_trap_init();
  // One loop per formula, the power-8 test outside them: with the power a uniform (the viewer
  // while a param moves) a CPU rasteriser runs both sides of a branch for every pixel, but a
  // loop that no pixel enters ends after one pass, so the untaken formula costs one iteration.
  if (power == 8.0) {
    for (int i = 0; i < iterations; i++) {
      r = length(z);
      if (r > bailout) break;
      float r2 = r * r;
      dr = 8.0 * r2 * r2 * r2 * r * dr + 1.0;
      z = fx_triplex_pow8(z) + p;
      trap = fx_trap_apply(trap, z, trap_mode, shape);
    }
  } else {
    for (int i = 0; i < iterations; i++) {
      r = length(z);
      if (r > bailout) break;
      float theta = acos(clamp(z.z / max(r, 1e-12), -1.0, 1.0)) * power;
      float phi = atan(z.y, z.x) * power;
      dr = power * pow(r, power - 1.0) * dr + 1.0;
      z = pow(r, power) * vec3(sin(theta) * cos(phi), sin(theta) * sin(phi), cos(theta)) + p;
      trap = fx_trap_apply(trap, z, trap_mode, shape);
    }
  }
  r = length(z);
  return Sdf(0.5 * log(max(r, 1e-12)) * r / dr, trap);
}

// The scene bound ("bound" above): from |p| > 2^(1/(n-1)) on, |z^n + p| > |z| and the orbit
// escapes, so the set lies inside that radius; 20% more holds the surface that a finite number of
// iterations leaves a little outside the set. Past the bailout the estimate is at least
// 0.5 ln(1.1) * 1.1 (10% past it), far above any hit threshold.
float fx_mandelbulb_bound(float power, float bailout) {
  float escape = power > 1.5 ? 1.2 * pow(2.0, 1.0 / (power - 1.0)) : 1e10;
  return min(1.1 * bailout, escape);
}

//--- instance
return fx_mandelbulb(p, $power, $iterations, $bailout, $trap, $trap_shape);
