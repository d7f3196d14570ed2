/* fxnode
{
  "name": "sphere_fold",
  "category": "fold",
  "output": "fold",
  "bound": "fx_fold_bound_sphere(@prev.bound, $fixed_radius2)",
  "doc": "Sphere fold (Mandelbox): scales z and dr up inside the minimum radius and inverts between it and the fixed radius.",
  "inputs": [
    {"name": "prev", "type": "fold", "optional": true, "doc": "The step that runs before this one (chain steps here)."}
  ],
  "params": [
    {"name": "min_radius2", "type": "float", "default": 0.25, "min": 0.0001, "max": 4.0, "doc": "Squared inner radius (0.25 classic, 0.2 in the seed)."},
    {"name": "fixed_radius2", "type": "float", "default": 1.0, "min": 0.0001, "max": 8.0, "doc": "Squared outer radius of the inversion."}
  ]
}
*/
//--- instance
@prev(s);
// The inner scale is hoisted (the //--- hoist section): computed once per pixel, not in every
// iteration (nodes/core/folds.glsl).
fx_fold_sphere(s, $min_radius2, $fixed_radius2, $inner_scale);
//--- hoist
float inner_scale = $fixed_radius2 / $min_radius2;
