/* fxnode
{
  "name": "menger_fold",
  "category": "fold",
  "output": "fold",
  "doc": "Menger fold: sorts the components of z so that x >= y >= z (use after an abs fold).",
  "inputs": [
    {"name": "prev", "type": "fold", "optional": true, "doc": "The step that runs before this one (chain steps here)."}
  ]
}
*/
//--- instance
@prev(s);
fx_fold_menger(s);
