/* fxnode
{
  "name": "abs_fold",
  "category": "fold",
  "output": "fold",
  "doc": "Absolute-value fold: mirrors z into the positive half on the chosen axes.",
  "inputs": [
    {"name": "prev", "type": "fold", "optional": true, "doc": "The step that runs before this one (chain steps here)."}
  ],
  "params": [
    {"name": "x", "type": "bool", "default": true, "fast_values": [true], "doc": "Fold the x axis."},
    {"name": "y", "type": "bool", "default": true, "fast_values": [true], "doc": "Fold the y axis."},
    {"name": "z", "type": "bool", "default": true, "fast_values": [true], "doc": "Fold the z axis."}
  ]
}
*/
//--- instance
@prev(s);
// The axis mask is hoisted: built once per pixel, not in every iteration (the toggles are uniforms
// in the viewer's uniform program).
fx_fold_abs(s, $mask);
//--- hoist
vec3 mask = vec3($x ? 1.0 : 0.0, $y ? 1.0 : 0.0, $z ? 1.0 : 0.0);
