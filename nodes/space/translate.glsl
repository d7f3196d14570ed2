/* fxnode
{
  "name": "translate",
  "category": "space",
  "output": "sdf",
  "bound": "fx_bound_translate(@in.bound, $offset)",
  "doc": "Moves a field by an offset (evaluates the input at p - offset).",
  "inputs": [
    {"name": "in", "type": "sdf", "doc": "The field to move."}
  ],
  "params": [
    {"name": "offset", "type": "vec3", "default": [0.0, 0.0, 0.0], "min": -100.0, "max": 100.0, "doc": "How far to move it."}
  ]
}
*/
//--- instance
return @in(p - $offset);
