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
return -b.d > a.d ? Sdf(-b.d, b.trap) : a;
