/* fxnode
{
  "name": "sierpinski_fold",
  "category": "fold",
  "output": "fold",
  "doc": "Sierpinski (tetrahedral) fold: reflects z across the planes x + y = 0, x + z = 0 and y + z = 0.",
  "inputs": [
    {"name": "prev", "type": "fold", "optional": true, "doc": "The step that runs before this one (chain steps here)."}
  ]
}
*/
//--- instance
@prev(s);
fx_fold_sierpinski(s);
