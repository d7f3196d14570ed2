/* fxnode
{
  "name": "smooth_subtraction",
  "category": "combine",
  "output": "sdf",
  "bound": "@a.bound",
  "doc": "Field a with field b carved out, the cut edge rounded over a distance k.",
  "inputs": [
    {"name": "a", "type": "sdf", "doc": "The field to carve."},
    {"name": "b", "type": "sdf", "doc": "The field removed from it."}
  ],
  "params": [
    {"name": "k", "type": "float", "default": 0.1, "min": 0.0001, "max": 10.0, "doc": "Blend distance."}
  ]
}
*/
//--- instance
Sdf a = @a(p);
Sdf b = @b(p);
float k = $k;
float h = clamp(0.5 - 0.5 * (a.d + b.d) / k, 0.0, 1.0);
return Sdf(mix(a.d, -b.d, h) + k * h * (1.0 - h), mix(a.trap, b.trap, h));
