/* fxnode
{
  "name": "icosahedral_fold",
  "category": "fold",
  "output": "fold",
  "doc": "Icosahedral fold (Knighty's kaleidoscopic IFS): abs plus three golden-ratio mirror planes.",
  "inputs": [
    {"name": "prev", "type": "fold", "optional": true, "doc": "The step that runs before this one (chain steps here)."}
  ]
}
*/
//--- instance
@prev(s);
fx_fold_icosahedral(s);
