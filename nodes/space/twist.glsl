/* fxnode
{
  "name": "twist",
  "category": "space",
  "output": "sdf",
  "bound": "fx_bound_about_origin(@in.bound)",
  "doc": "Twists space about the y axis in proportion to height (the distance is scaled down to stay safe).",
  "inputs": [
    {"name": "in", "type": "sdf", "doc": "The field to twist."}
  ],
  "params": [
    {"name": "rate", "type": "float", "default": 1.0, "min": -10.0, "max": 10.0, "doc": "Radians of twist per unit of height."},
    {"name": "safety", "type": "float", "default": 0.6, "min": 0.05, "max": 1.0, "doc": "Factor on the distance (lower for stronger twists)."}
  ]
}
*/
//--- instance
float a = $rate * p.y;
float c = cos(a), s = sin(a);
Sdf r = @in(vec3(c * p.x - s * p.z, p.y, s * p.x + c * p.z));
r.d *= $safety;
return r;
