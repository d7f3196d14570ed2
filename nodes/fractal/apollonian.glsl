/* fxnode
{
  "name": "apollonian",
  "category": "fractal",
  "output": "sdf",
  "doc": "An Apollonian (inversion) fractal: periodic tiling plus sphere inversion, repeated (after Quilez).",
  "params": [
    {"name": "inversion", "type": "float", "default": 1.2, "min": 0.5, "max": 2.0, "doc": "Inversion strength k / r^2; near 1 to 1.3 keeps the sphere packing."},
    {"name": "period", "type": "float", "default": 2.0, "min": 0.5, "max": 8.0, "doc": "Size of the repeated cell."},
    {"name": "iterations", "type": "int", "default": 8, "min": 1, "max": 32, "doc": "Inversion iterations."},
    {"name": "size", "type": "float", "default": 1.0, "min": 0.1, "max": 10.0, "doc": "Overall scale of the pattern."},
    {"name": "trap", "type": "enum", "options": ["axes", "point", "plane", "shell"], "default": "axes", "doc": "Orbit trap in the w channel: min r^2, or min distance to a point, a plane or a sphere shell (xyz: min |x|, |y|, |z|)."},
    {"name": "trap_shape", "type": "vec4", "default": [0.0, 0.0, 0.0, 1.0], "min": -8.0, "max": 8.0, "doc": "Trap shape: point xyz; plane normal xyz and offset w; shell centre xyz and radius w."}
  ]
}
*/
Sdf fx_apollonian(vec3 p, float k, float period, int iterations, float size, int trap, vec4 shape) {
  vec3 z = p / size;
  float scale = 1.0;
  vec4 tr = fx_trap_init();
  float h = 0.5 * period;
  for (int i = 0; i < iterations; i++) {
    z = -h + period * fract(0.5 * z / h + 0.5);
    float r2 = max(dot(z, z), 1e-12);
    tr = fx_trap_apply(tr, z, trap, shape);
    float f = k / r2;
    z *= f;
    scale *= f;
  }
  return Sdf(0.25 * abs(z.y) / scale * size, tr);
}

//--- instance
return fx_apollonian(p, $inversion, $period, $iterations, $size, $trap, $trap_shape);
