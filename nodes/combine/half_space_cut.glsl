/* fxnode
{
  "name": "half_space_cut",
  "category": "combine",
  "output": "sdf",
  "bound": "@in.bound",
  "doc": "Cuts a field with a plane, keeping the side behind the normal (the seed's Julia cut at z = 0, Figure 18).",
  "inputs": [
    {"name": "in", "type": "sdf", "doc": "The field to cut."}
  ],
  "params": [
    {"name": "normal", "type": "vec3", "default": [0.0, 0.0, -1.0], "fast_values": [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]], "min": -1.0, "max": 1.0, "doc": "The removed side is where this points (normalised here; must not be zero)."},
    {"name": "offset", "type": "float", "default": 0.0, "min": -100.0, "max": 100.0, "doc": "Position of the cut plane along the normal."}
  ]
}
*/
//--- instance
Sdf a = @in(p);
float h = dot(p, $unit_normal) - $offset;  // hoisted: once per pixel, not per field evaluation
if (h > a.d) return Sdf(h, a.trap);  // not ?: : WebGL refuses it on structures
return a;
//--- hoist
vec3 unit_normal = normalize($normal);
