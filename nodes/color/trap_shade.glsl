/* fxnode
{
  "name": "trap_shade",
  "category": "color",
  "output": "color",
  "doc": "The seed's orbit-trap shading (report 3.5.3, Figure 5): a trap channel used directly as the grey level of a tint.",
  "params": [
    {"name": "channel", "type": "enum", "options": ["x", "y", "z", "w"], "default": "w", "doc": "Which trap channel (w: min r^2 by default)."},
    {"name": "gain", "type": "float", "default": 0.3, "min": 0.0, "max": 100.0, "doc": "Scale of the shade (min r^2 runs to about the bailout squared)."},
    {"name": "exponent", "type": "float", "default": 2.0, "min": 0.05, "max": 16.0, "doc": "Contrast: the channel is raised to this power."},
    {"name": "tint", "type": "color", "default": [1.0, 1.0, 1.0], "min": 0.0, "max": 1.0, "doc": "Colour multiplied by the shade."}
  ]
}
*/
//--- instance
return $tint * fx_trap_shade(s.trap, $channel, $gain, $exponent);
