/* fxnode
{
  "name": "bulb_pow2",
  "category": "fold",
  "output": "fold",
  "doc": "White and Nylander's original squaring (Mandelbulb power 2, z up): x' = (x^2 - y^2) k, y' = 2 x y k, z' = z_sign 2 z sqrt(x^2 + y^2), k = 1 - z^2 / (x^2 + y^2); dr = 2 r dr (follow with scale_offset add_c, scale 1).",
  "inputs": [
    {"name": "prev", "type": "fold", "optional": true, "doc": "The step that runs before this one (chain steps here)."}
  ],
  "params": [
    {"name": "z_sign", "type": "float", "default": -1.0, "min": -1.0, "max": 1.0, "doc": "Sign of the new z: -1 is the published formula (and Mandelbulber2's), +1 its mirror."},
    {"name": "dr_offset", "type": "float", "default": 0.0, "min": -1.0, "max": 1.0, "doc": "Added to dr after the squaring: -1 cancels the +1 of a following scale_offset add_c, which is how Mandelbulber2's Mandelbulb Power 2 (formula 3) runs its derivative (dr = 2 r dr)."}
  ]
}
*/
// The squaring of the triplex (x, y, z) in its original, algebraic form (Daniel White's 2009
// "true 3D Mandelbrot" thread, Paul Nylander's formula): |z'| = |z|^2, with the azimuth doubled
// and the latitude doubled (z' = -2 z rho: the latitude measured towards -z).
void fx_bulb_pow2_step(inout FoldState s, float z_sign, float dr_offset) {
  vec3 z = s.z;
  float x2 = z.x * z.x;
  float y2 = z.y * z.y;
  float rho2 = x2 + y2;
  float k = 1.0 - z.z * z.z / max(rho2, 1e-30);
  s.dr = 2.0 * length(z) * s.dr + dr_offset;
  s.z = vec3((x2 - y2) * k, 2.0 * z.x * z.y * k, z_sign * 2.0 * z.z * sqrt(rho2));
}

//--- instance
@prev(s);
fx_bulb_pow2_step(s, $z_sign, $dr_offset);
