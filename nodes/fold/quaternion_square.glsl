/* fxnode
{
  "name": "quaternion_square",
  "category": "fold",
  "output": "fold",
  "doc": "Quaternion square without a constant: q = (z, w) -> (x^2 - y^2 - z^2 - w^2, 2xy, 2xz, 2xw), dr = 2 |q| dr + dr_offset (follow with scale_offset add_c for the Mandelbrot set or constant for a Julia set; end with the log estimate).",
  "inputs": [
    {"name": "prev", "type": "fold", "optional": true, "doc": "The step that runs before this one (chain steps here)."}
  ],
  "params": [
    {"name": "dr_offset", "type": "float", "default": 0.0, "min": -1.0, "max": 1.0, "doc": "Added to dr after the squaring: -1 cancels the +1 of a following scale_offset add_c, which is how Mandelbulber2's Quaternion (formula 5) runs its derivative (dr = 2 |q| dr)."}
  ]
}
*/
// The quaternion square with x the real part (Hamilton's product q q: the cross terms cancel, so
// only the real-times-imaginary terms remain). quat_square is the same square with its Julia
// constant built in; this step leaves the constant to the step after it, so that Mandelbrot-type
// (+ c) and hybrid chains can use it.
void fx_quaternion_square_step(inout FoldState s, float dr_offset) {
  vec4 q = vec4(s.z, s.w);
  s.dr = 2.0 * length(q) * s.dr + dr_offset;
  q = vec4(q.x * q.x - dot(q.yzw, q.yzw), 2.0 * q.x * q.yzw);
  s.z = q.xyz;
  s.w = q.w;
}

//--- instance
@prev(s);
fx_quaternion_square_step(s, $dr_offset);
