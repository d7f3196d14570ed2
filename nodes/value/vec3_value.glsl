/* fxnode
{
  "name": "vec3_value",
  "category": "value",
  "output": "vec3",
  "doc": "A vector: one control that can drive several vector parameters at once.",
  "params": [
    {"name": "value", "type": "vec3", "default": [0.0, 0.0, 0.0], "min": -10000.0, "max": 10000.0, "doc": "The value."}
  ]
}
*/
//--- instance
return $value;
