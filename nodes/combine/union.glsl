/* fxnode
{
  "name": "union",
  "category": "combine",
  "output": "sdf",
  "bound": "fx_bound_union(@a.bound, @b.bound)",
  "doc": "The union of two fields: the nearer surface, with its orbit trap.",
  "inputs": [
    {"name": "a", "type": "sdf", "doc": "First field."},
    {"name": "b", "type": "sdf", "doc": "Second field."}
  ]
}
*/
//--- instance
Sdf a = @a(p);
Sdf b = @b(p);
if (a.d < b.d) return a;  // not ?: : WebGL refuses it on structures
return b;
