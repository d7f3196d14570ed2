/* fxnode
{
  "name": "hypercomplex_square",
  "category": "fold",
  "output": "fold",
  "doc": "Hypercomplex square (David Makin's 3D hypercomplex Mandelbrot, Mandelbulber2's form): q = (z, w) -> (x^2 - y^2 - z^2 - w^2, 2(xy - zw), 2(xz - yw), 2(xw - yz)); dr = 2 |q| dr + dr_offset (follow with scale_offset add_c, scale 1; end with the log estimate).",
  "inputs": [
    {"name": "prev", "type": "fold", "optional": true, "doc": "The step that runs before this one (chain steps here)."}
  ],
  "params": [
    {"name": "dr_offset", "type": "float", "default": 0.0, "min": -1.0, "max": 1.0, "doc": "Added to dr after the squaring: -1 cancels the +1 of a following scale_offset add_c, which is how Mandelbulber2's Hypercomplex (formula 4) runs its derivative (dr = 2 |q| dr)."}
  ]
}
*/
// A 4D squaring with the fourth component carried in s.w (the 3D slice starts at w = 0: the
// iterate node's w param). The signs are the ones that reproduce Mandelbulber2's renders (of the
// sixteen sign choices of the zw, yw, yz and w^2 terms this one and its mirror w -> -w match; the
// commutative-quaternion square x^2 - y^2 - z^2 + w^2, ..., 2(xw + yz) does not).
void fx_hypercomplex_square_step(inout FoldState s, float dr_offset) {
  vec4 q = vec4(s.z, s.w);
  s.dr = 2.0 * length(q) * s.dr + dr_offset;
  s.z = vec3(q.x * q.x - q.y * q.y - q.z * q.z - q.w * q.w,
             2.0 * (q.x * q.y - q.z * q.w),
             2.0 * (q.x * q.z - q.y * q.w));
  s.w = 2.0 * (q.x * q.w - q.y * q.z);
}

//--- instance
@prev(s);
fx_hypercomplex_square_step(s, $dr_offset);
