/* fxnode
{
  "name": "sphere_fold",
  "category": "fold",
  "output": "fold",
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
fx_fold_sphere(s, $min_radius2, $fixed_radius2);
