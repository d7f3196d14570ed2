/* fxnode
{
  "name": "scale_offset",
  "category": "fold",
  "output": "fold",
  "bound": "fx_fold_bound_scale_offset(@prev.bound, $scale, $mode)",
  "doc": "Scale and offset: z = scale z + c (Mandelbrot), + offset (Julia), or - offset (scale - 1) (IFS); updates dr.",
  "inputs": [
    {"name": "prev", "type": "fold", "optional": true, "doc": "The step that runs before this one (chain steps here)."}
  ],
  "params": [
    {"name": "scale", "type": "float", "default": 2.0, "min": -8.0, "max": 8.0, "doc": "Scale factor (Mandelbox 2 or -1.5, seed 2.8; Sierpinski 2; Menger 3; 1 after a bulb step)."},
    {"name": "mode", "type": "enum", "options": ["add_c", "constant", "ifs"], "default": "add_c", "doc": "add_c: + the original point; constant: + offset; ifs: - offset (scale - 1)."},
    {"name": "offset", "type": "vec3", "default": [1.0, 1.0, 1.0], "min": -8.0, "max": 8.0, "doc": "The constant (constant mode) or the IFS centre (ifs mode)."}
  ]
}
*/
//--- instance
@prev(s);
// The param-only terms are hoisted (the //--- hoist section): computed once per pixel, not in
// every iteration (nodes/core/folds.glsl).
fx_fold_scale_offset(s, $scale, $mode, $terms);
//--- hoist
vec4 terms = fx_scale_offset_terms($scale, $mode, $offset);
