/* fxnode
{
  "name": "fuzz_ball",
  "category": "primitive",
  "output": "sdf",
  "doc": "A sphere.",
  "inputs": [{"name": "inner", "type": "sdf", "optional": true, "default": "fx_none_sdf", "doc": "Unused."}],
  "params": [
    {"name": "radius", "type": "float", "default": 1.0, "min": 0.001, "max": 100.0, "doc": "Radius."},
    {"name": "mode", "type": "enum", "options": ["a", "b"], "default": "a", "doc": "A choice."},
    {"name": "tint", "type": "color", "default": [1, 0.5, 0.25], "doc": "A colour."}
  ]
}
*/
float fx_fuzz_ball(vec3 p, float r) { return length(p) - r; }

//--- instance
return Sdf(fx_fuzz_ball(p, $radius), vec4(@inner(p).d));
