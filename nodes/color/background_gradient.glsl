/* fxnode
{
  "name": "background_gradient",
  "category": "color",
  "output": "color",
  "doc": "A sky gradient by ray elevation: bottom colour below the horizon, top colour overhead.",
  "params": [
    {"name": "top", "type": "color", "default": [0.25, 0.35, 0.55], "min": 0.0, "max": 1.0, "doc": "Colour looking straight up."},
    {"name": "bottom", "type": "color", "default": [0.03, 0.03, 0.05], "min": 0.0, "max": 1.0, "doc": "Colour looking straight down."},
    {"name": "horizon", "type": "float", "default": 0.0, "min": -1.0, "max": 1.0, "doc": "Elevation (sine of the angle) where the colours meet halfway."},
    {"name": "sharpness", "type": "float", "default": 1.5, "min": 0.1, "max": 20.0, "doc": "How quickly the colours change about the horizon."}
  ]
}
*/
//--- instance
float k = clamp(0.5 + 0.5 * $sharpness * (s.rd.y - $horizon), 0.0, 1.0);
return mix($bottom, $top, k);
