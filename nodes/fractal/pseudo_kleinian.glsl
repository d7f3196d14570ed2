/* fxnode
{
  "name": "pseudo_kleinian",
  "category": "fractal",
  "output": "sdf",
  "doc": "Pseudo Kleinian (Knighty, Theli-at; Mandelbulber2 formula 103): box fold to +-csize, inversion by max(size_r2 / r2, 1), + offset, until z stops moving; ends with max(rxy - thickness, |rxy z| / |z|) / dr. z up.",
  "params": [
    {"name": "iterations", "type": "int", "default": 30, "min": 1, "max": 250, "loop": true, "doc": "Most iterations (an imported scene takes Mandelbulber2's N); the loop also ends once an iteration leaves z unchanged."},
    {"name": "csize", "type": "vec3", "default": [0.7, 0.7, 0.7], "min": 0.0, "max": 8.0, "doc": "Half size of the folding box (Mandelbulber2 Csize)."},
    {"name": "size_r2", "type": "float", "default": 0.5, "min": 0.0001, "max": 8.0, "doc": "Inversion: z *= max(size_r2 / |z|^2, 1) (Mandelbulber2 Size R2)."},
    {"name": "offset", "type": "vec3", "default": [0.0, 0.0, 0.0], "min": -8.0, "max": 8.0, "doc": "Added to z after the inversion (Mandelbulber2 Offset; the Julia seed)."},
    {"name": "de_tweak", "type": "float", "default": 0.05, "min": -1.0, "max": 1.0, "doc": "Derivative tweak: dr *= k + de_tweak each iteration (Mandelbulber2 DEadd); thickens the surface."},
    {"name": "thickness", "type": "float", "default": 1.0, "min": -8.0, "max": 8.0, "doc": "Radius of the end cylinder in max(rxy - thickness, |rxy z| / |z|) (Mandelbulber2 PK DE factor)."},
    {"name": "de_offset", "type": "float", "default": 0.0, "min": -1.0, "max": 1.0, "doc": "Subtracted from the end shape before the division by dr (Mandelbulber2 Analytic DE offset0; untested)."},
    {"name": "bailout", "type": "float", "default": 100.0, "min": 0.0, "max": 1000.0, "doc": "Stop once |z| exceeds this (0: never)."}
  ]
}
*/
// Knighty's pseudo-Kleinian: a scale-1 Julia "box" (fold, then a sphere inversion that never
// shrinks) whose orbit lands in a cylinder-and-plane shape; Theli-at's end estimate.
Sdf fx_pseudo_kleinian(vec3 p, int iterations, vec3 csize, float size_r2, vec3 offset, float tweak,
                       float thickness, float de_offset, float bailout) {
  FoldState s = fx_fold_begin(p, 0.0);
  float bail2 = bailout * bailout;
  for (int i = 0; i < iterations; i++) {
    s.i = i;
    vec3 z0 = s.z;
    s.z = 2.0 * clamp(s.z, -csize, csize) - s.z;
    float k = max(size_r2 / max(dot(s.z, s.z), 1e-30), 1.0);
    s.z = s.z * k + offset;
    s.dr *= k + tweak;
    s.trap = fx_trap_update(s.trap, s.z);
    if (s.z == z0) break;  // a fixed point: nothing changes any more (and dr stops growing)
    if (bail2 > 0.0 && dot(s.z, s.z) > bail2) break;
  }
  float rxy = length(s.z.xy);
  float d = max(rxy - thickness, abs(rxy * s.z.z) / max(length(s.z), 1e-30));
  return Sdf((d - de_offset) / abs(s.dr), s.trap);
}

//--- instance
return fx_pseudo_kleinian(p, $iterations, $csize, $size_r2, $offset, $de_tweak, $thickness, $de_offset, $bailout);
