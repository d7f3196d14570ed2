/* fxnode
{
  "name": "fog",
  "category": "effect",
  "output": "effect",
  "doc": "Distance fog (report 3.5.8): mixes hit colours towards the fog colour with the marched distance.",
  "inputs": [
    {"name": "prev", "type": "effect", "optional": true, "doc": "The effect applied before this one (chain effects here)."}
  ],
  "params": [
    {"name": "color", "type": "color", "default": [0.5, 0.6, 0.7], "min": 0.0, "max": 1.0, "doc": "Fog colour (match the background)."},
    {"name": "mode", "type": "enum", "options": ["exp", "exp2", "linear"], "default": "exp", "doc": "Falloff: exponential, squared exponential, or linear from start to end."},
    {"name": "density", "type": "float", "default": 0.15, "min": 0.0, "max": 100.0, "soft_min": 0.0, "soft_max": 2.0, "scale": "log", "doc": "Exponential modes: fog per unit of distance."},
    {"name": "start", "type": "float", "default": 1.0, "min": 0.0, "max": 10000.0, "doc": "Linear mode: where the fog starts (and the exponential modes' fog-free distance)."},
    {"name": "end", "type": "float", "default": 10.0, "min": 0.0, "max": 10000.0, "doc": "Linear mode: where it is total."},
    {"name": "misses", "type": "bool", "default": false, "doc": "Also fog rays that missed (the sky turns to fog colour)."}
  ]
}
*/
//--- instance
vec3 c = @prev(col, s);
if (!s.hit && !$misses) return c;
float d = max(s.t - $start, 0.0);
float f;
if ($mode == 0) f = 1.0 - exp(-$density * d);
else if ($mode == 1) f = 1.0 - exp(-$density * $density * d * d);
else f = clamp((s.t - $start) / max($end - $start, 1e-6), 0.0, 1.0);
return mix(c, $color, f);
