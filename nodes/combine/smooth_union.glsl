/* fxnode
{
  "name": "smooth_union",
  "category": "combine",
  "output": "sdf",
  "bound": "fx_bound_grow(fx_bound_union(@a.bound, @b.bound), 0.25 * $k)",
  "doc": "A union that blends the two surfaces together over a distance k (polynomial smooth minimum); traps blend too.",
  "inputs": [
    {"name": "a", "type": "sdf", "doc": "First field."},
    {"name": "b", "type": "sdf", "doc": "Second field."}
  ],
  "params": [
    {"name": "k", "type": "float", "default": 0.25, "min": 0.0001, "max": 10.0, "doc": "Blend distance."}
  ]
}
*/
//--- instance
Sdf a = @a(p);
Sdf b = @b(p);
float k = $k;
float h = clamp(0.5 + 0.5 * (b.d - a.d) / k, 0.0, 1.0);
return Sdf(mix(b.d, a.d, h) - k * h * (1.0 - h), mix(b.trap, a.trap, h));
