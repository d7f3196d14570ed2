/* fxnode
{
  "name": "sine",
  "category": "value",
  "output": "float",
  "doc": "offset + amplitude sin(frequency x + phase): an oscillation (link time to x to animate).",
  "params": [
    {"name": "x", "type": "float", "default": 0.0, "min": -10000.0, "max": 10000.0, "doc": "The input (link a time node here)."},
    {"name": "amplitude", "type": "float", "default": 1.0, "min": -1000.0, "max": 1000.0, "doc": "Half the swing."},
    {"name": "frequency", "type": "float", "default": 1.0, "min": -100.0, "max": 100.0, "doc": "Radians per unit of x."},
    {"name": "phase", "type": "float", "default": 0.0, "min": -100.0, "max": 100.0, "doc": "Phase in radians."},
    {"name": "offset", "type": "float", "default": 0.0, "min": -1000.0, "max": 1000.0, "doc": "Centre value."}
  ]
}
*/
//--- instance
return $offset + $amplitude * sin($frequency * $x + $phase);
