/* fxnode
{
  "name": "benesi_pine_tree",
  "category": "fold",
  "output": "fold",
  "doc": "Mandelbulber's Benesi Pine Tree (formula 66, Benesi's fast power-2 pine tree, x the main axis), with its own + c (times a per-axis multiplier).",
  "inputs": [
    {"name": "prev", "type": "fold", "optional": true, "doc": "The step that runs before this one (chain steps here)."}
  ],
  "params": [
    {"name": "c_multiplier", "type": "vec3", "default": [1.0, 0.0, 0.0], "min": -10.0, "max": 10.0, "doc": "Factors on the added point: z += c * this (MB2 transf_constant_multiplier_100; the default adds c.x only; Mandelbulber's UI speaks of a c.y/c.z swap, but its renders match no swap with this y/z order)."},
    {"name": "angle", "type": "float", "default": 0.0, "min": -360.0, "max": 360.0, "doc": "Symmetric rotation, degrees: turns y and z about the x axis before each iteration (MB2 transf_angle_0)."}
  ]
}
*/
// One iteration: (x, y, z) -> (x^2 - y^2 - z^2, t (y^2 - z^2), 2 t y z) + c mul with
// t = 2 x / sqrt(y^2 + z^2); dr = 2 |z| dr + 1 (end with the log estimate). cs: cos and sin of the
// symmetric rotation (untested: no example uses it).
void fx_benesi_pine_tree(inout FoldState s, vec3 mul, vec2 cs) {
  vec3 z = s.z;
  z.yz = vec2(cs.x * z.y - cs.y * z.z, cs.y * z.y + cs.x * z.z);
  float r = length(z);
  float x2 = z.x * z.x, y2 = z.y * z.y, zz2 = z.z * z.z;
  float q = y2 + zz2;
  float t = q > 0.0 ? 2.0 * z.x / sqrt(q) : 0.0;
  vec3 n;
  n.x = x2 - y2 - zz2;
  n.y = t * (y2 - zz2);
  n.z = t * 2.0 * z.y * z.z;
  s.z = n + s.c * mul;
  s.dr = 2.0 * r * s.dr + 1.0;
}

//--- instance
@prev(s);
fx_benesi_pine_tree(s, $c_multiplier, $cs);
//--- hoist
vec2 cs = vec2(cos(radians($angle)), sin(radians($angle)));
