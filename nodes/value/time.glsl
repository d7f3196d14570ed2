/* fxnode
{
  "name": "time",
  "category": "value",
  "output": "float",
  "doc": "Seconds since the start, scaled and offset: link it to any float parameter to animate it.",
  "params": [
    {"name": "speed", "type": "float", "default": 1.0, "min": -100.0, "max": 100.0, "doc": "Units per second."},
    {"name": "offset", "type": "float", "default": 0.0, "min": -10000.0, "max": 10000.0, "doc": "Value at time 0."}
  ]
}
*/
//--- instance
return fx_time * $speed + $offset;
