/* fxnode
{
  "name": "box_fold",
  "category": "fold",
  "output": "fold",
  "bound": "fx_fold_bound_box(@prev.bound, $limit)",
  "doc": "Box fold (Mandelbox): reflects each component of z about +-limit when it lies beyond it.",
  "inputs": [
    {"name": "prev", "type": "fold", "optional": true, "doc": "The step that runs before this one (chain steps here)."}
  ],
  "params": [
    {"name": "limit", "type": "float", "default": 1.0, "min": 0.01, "max": 4.0, "doc": "Folding limit (1 for the classic Mandelbox)."}
  ]
}
*/
//--- instance
@prev(s);
fx_fold_box(s, $limit);
