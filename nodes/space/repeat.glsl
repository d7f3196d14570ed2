/* fxnode
{
  "name": "repeat",
  "category": "space",
  "output": "sdf",
  "doc": "Domain repetition: copies a field on a grid of cells, optionally only a limited number of copies per axis.",
  "inputs": [
    {"name": "in", "type": "sdf", "doc": "The field to repeat (should fit inside one cell)."}
  ],
  "params": [
    {"name": "period", "type": "vec3", "default": [3.0, 3.0, 3.0], "min": 0.01, "max": 1000.0, "doc": "Cell size per axis."},
    {"name": "limited", "type": "bool", "default": false, "doc": "Limit the copies to count cells each side of the origin."},
    {"name": "count", "type": "vec3", "default": [2.0, 2.0, 2.0], "min": 0.0, "max": 100.0, "doc": "Copies each side of the origin per axis, when limited (0: only the centre)."}
  ]
}
*/
//--- instance
vec3 c = $period;
vec3 id = floor(p / c + 0.5);
if ($limited) id = clamp(id, -$count, $count);
return @in(p - c * id);
