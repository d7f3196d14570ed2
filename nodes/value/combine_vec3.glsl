/* fxnode
{
  "name": "combine_vec3",
  "category": "value",
  "output": "vec3",
  "doc": "Builds a vector from three numbers (link value nodes to any of them).",
  "params": [
    {"name": "x", "type": "float", "default": 0.0, "min": -10000.0, "max": 10000.0, "doc": "x component."},
    {"name": "y", "type": "float", "default": 0.0, "min": -10000.0, "max": 10000.0, "doc": "y component."},
    {"name": "z", "type": "float", "default": 0.0, "min": -10000.0, "max": 10000.0, "doc": "z component."}
  ]
}
*/
//--- instance
return vec3($x, $y, $z);
