/* fxnode
{
  "name": "rainbow",
  "category": "color",
  "output": "color",
  "doc": "The seed's rainbow (Figure 11): the hue cycles with a trap channel or another surface value.",
  "params": [
    {"name": "source", "type": "enum", "options": ["trap_x", "trap_y", "trap_z", "trap_w", "steps", "distance", "height", "radius", "normal_y"], "default": "trap_w", "doc": "What drives the colour: an orbit-trap channel, the march steps, the hit distance, height, radius or normal."},
    {"name": "scale", "type": "float", "default": 1.0, "min": -100.0, "max": 100.0, "doc": "The source is multiplied by this..."},
    {"name": "offset", "type": "float", "default": 0.0, "min": -100.0, "max": 100.0, "doc": "...and this is added."},
    {"name": "saturation", "type": "float", "default": 0.75, "min": 0.0, "max": 1.0, "doc": "Colour saturation."},
    {"name": "value", "type": "float", "default": 0.9, "min": 0.0, "max": 1.0, "doc": "Brightness."}
  ]
}
*/
//--- instance
return fx_hsv(fx_color_source(s, $source) * $scale + $offset, $saturation, $value);
