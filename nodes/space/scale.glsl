/* fxnode
{
  "name": "scale",
  "category": "space",
  "output": "sdf",
  "bound": "fx_bound_scale(@in.bound, $factor)",
  "doc": "Scales a field uniformly about the origin, correcting the distance so it stays a distance.",
  "inputs": [
    {"name": "in", "type": "sdf", "doc": "The field to scale."}
  ],
  "params": [
    {"name": "factor", "type": "float", "default": 0.5, "min": 0.001, "max": 1000.0, "doc": "Size factor (2 doubles the object)."}
  ]
}
*/
//--- instance
Sdf a = @in(p / $factor);
a.d *= $factor;
return a;
