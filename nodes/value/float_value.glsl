/* fxnode
{
  "name": "float_value",
  "category": "value",
  "output": "float",
  "doc": "A number: one slider that can drive several parameters at once.",
  "params": [
    {"name": "value", "type": "float", "default": 1.0, "min": -10000.0, "max": 10000.0, "doc": "The value."}
  ]
}
*/
//--- instance
return $value;
