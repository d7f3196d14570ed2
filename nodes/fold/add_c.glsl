/* fxnode
{
  "name": "add_c",
  "category": "fold",
  "output": "fold",
  "doc": "Adds the original point times a per-axis factor (Mandelbulber2's + c with fractal_constant_factor): z += factor c, dr += 1.",
  "inputs": [
    {"name": "prev", "type": "fold", "optional": true, "doc": "The step that runs before this one (chain steps here)."}
  ],
  "params": [
    {"name": "factor", "type": "vec3", "default": [1.0, 1.0, 1.0], "min": -8.0, "max": 8.0, "doc": "Per-axis factor on c (fractal_constant_factor)."}
  ]
}
*/
//--- instance
@prev(s);
s.z += $factor * s.c;
s.dr += 1.0;
