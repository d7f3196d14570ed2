/* fxnode
{
  "name": "bad_doc",
  "category": "primitive",
  "output": "sdf",
  "doc": "A sphere whose param doc is a number.",
  "inputs": [{"name": "inner", "type": "sdf", "optional": "yes", "doc": 3}],
  "params": [{"name": "radius", "type": "float", "default": 1.0, "doc": 7}]
}
*/
//--- instance
return Sdf(length(p) - $radius, fx_trap_init());
