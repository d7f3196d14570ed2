/* fxnode
{
  "name": "subtraction",
  "category": "combine",
  "output": "sdf",
  "bound": "@a.bound",
  "doc": "Field a with field b carved out of it (a minus b).",
  "inputs": [
    {"name": "a", "type": "sdf", "doc": "The field to carve."},
    {"name": "b", "type": "sdf", "doc": "The field removed from it."}
  ]
}
*/
//--- instance
Sdf a = @a(p);
Sdf b = @b(p);
if (-b.d > a.d) return Sdf(-b.d, b.trap);  // not ?: : WebGL refuses it on structures
return a;
