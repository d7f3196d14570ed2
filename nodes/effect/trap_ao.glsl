/* fxnode
{
  "name": "trap_ao",
  "category": "effect",
  "output": "effect",
  "doc": "The seed's orbit-trap ambient occlusion (report 3.5.3, Figure 6): darkens hits by a trap channel (crevices have small min r^2).",
  "inputs": [
    {"name": "prev", "type": "effect", "optional": true, "doc": "The effect applied before this one (chain effects here)."}
  ],
  "params": [
    {"name": "channel", "type": "enum", "options": ["x", "y", "z", "w"], "default": "w", "doc": "Which trap channel (w: min r^2)."},
    {"name": "gain", "type": "float", "default": 0.3, "min": 0.0, "max": 100.0, "doc": "Scale of the shade before clamping to 1."},
    {"name": "exponent", "type": "float", "default": 2.0, "min": 0.05, "max": 16.0, "doc": "Contrast of the shade."},
    {"name": "strength", "type": "float", "default": 1.0, "min": 0.0, "max": 1.0, "doc": "How much of the shade is applied."}
  ]
}
*/
//--- instance
vec3 c = @prev(col, s);
if (!s.hit) return c;
return c * mix(1.0, fx_trap_shade(s.trap, $channel, $gain, $exponent), $strength);
