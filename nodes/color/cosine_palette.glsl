/* fxnode
{
  "name": "cosine_palette",
  "category": "color",
  "output": "color",
  "doc": "Quilez's cosine palette a + b cos(2 pi (c t + d)), t read from a trap channel or another surface value.",
  "params": [
    {"name": "source", "type": "enum", "options": ["trap_x", "trap_y", "trap_z", "trap_w", "steps", "distance", "height", "radius", "normal_y"], "default": "trap_w", "doc": "What drives the colour: an orbit-trap channel, the march steps, the hit distance, height, radius or normal."},
    {"name": "scale", "type": "float", "default": 1.0, "min": -100.0, "max": 100.0, "doc": "The source is multiplied by this..."},
    {"name": "offset", "type": "float", "default": 0.0, "min": -100.0, "max": 100.0, "doc": "...and this is added."},
    {"name": "a", "type": "color", "default": [0.5, 0.5, 0.5], "min": 0.0, "max": 1.0, "doc": "Mean colour."},
    {"name": "b", "type": "color", "default": [0.5, 0.5, 0.5], "min": 0.0, "max": 1.0, "doc": "Amplitude per channel."},
    {"name": "c", "type": "vec3", "default": [1.0, 1.0, 1.0], "min": 0.0, "max": 8.0, "doc": "Frequency per channel."},
    {"name": "d", "type": "vec3", "default": [0.0, 0.33, 0.67], "min": 0.0, "max": 1.0, "doc": "Phase per channel."}
  ]
}
*/
//--- instance
float t = fx_color_source(s, $source) * $scale + $offset;
return clamp($a + $b * cos(6.28318530718 * ($c * t + $d)), 0.0, 1.0);
