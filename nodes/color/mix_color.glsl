/* fxnode
{
  "name": "mix_color",
  "category": "color",
  "output": "color",
  "doc": "Combines two colour inputs: mix by a factor, multiply or add.",
  "inputs": [
    {"name": "a", "type": "color", "doc": "First colour."},
    {"name": "b", "type": "color", "doc": "Second colour."}
  ],
  "params": [
    {"name": "mode", "type": "enum", "options": ["mix", "multiply", "add"], "default": "mix", "doc": "How to combine them."},
    {"name": "factor", "type": "float", "default": 0.5, "min": 0.0, "max": 1.0, "doc": "Mix: the share of b; multiply and add: the strength of b."}
  ]
}
*/
//--- instance
vec3 a = @a(s);
vec3 b = @b(s);
if ($mode == 0) return mix(a, b, $factor);
if ($mode == 1) return a * mix(vec3(1.0), b, $factor);
return a + b * $factor;
