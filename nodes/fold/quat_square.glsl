/* fxnode
{
  "name": "quat_square",
  "category": "fold",
  "output": "fold",
  "doc": "Quaternion Julia step: q = q^2 + c on q = (z, w), with dr = 2 |q| dr (end with the log estimate).",
  "inputs": [
    {"name": "prev", "type": "fold", "optional": true, "doc": "The step that runs before this one (chain steps here)."}
  ],
  "params": [
    {"name": "c", "type": "vec4", "default": [0.3, 0.3, 0.3, 0.3], "min": -2.0, "max": 2.0, "doc": "The Julia constant (the seed: 0.3 in all four components)."}
  ]
}
*/
//--- instance
@prev(s);
fx_fold_quat_square(s, $c);
