/* fxnode
{
  "name": "intersection",
  "category": "combine",
  "output": "sdf",
  "bound": "fx_bound_intersect(@a.bound, @b.bound)",
  "doc": "The intersection of two fields: where both are solid; the trap comes from the farther surface.",
  "inputs": [
    {"name": "a", "type": "sdf", "doc": "First field."},
    {"name": "b", "type": "sdf", "doc": "Second field."}
  ]
}
*/
//--- instance
Sdf a = @a(p);
Sdf b = @b(p);
if (a.d > b.d) return a;  // not ?: : WebGL refuses it on structures
return b;
