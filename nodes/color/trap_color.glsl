/* fxnode
{
  "name": "trap_color",
  "category": "color",
  "output": "color",
  "doc": "The seed's orbit-trap colouring: a base colour mixed towards one colour per trap channel (min |x|, |y|, |z| and min r^2).",
  "params": [
    {"name": "base", "type": "color", "default": [0.75, 0.4, 0.12], "min": 0.0, "max": 1.0, "doc": "Colour where no trap channel is close."},
    {"name": "color_x", "type": "color", "default": [0.1, 0.25, 0.6], "min": 0.0, "max": 1.0, "doc": "Colour near the orbit's closest approach to the x = 0 plane."},
    {"name": "color_y", "type": "color", "default": [0.85, 0.8, 0.6], "min": 0.0, "max": 1.0, "doc": "Colour near the closest approach to y = 0."},
    {"name": "color_z", "type": "color", "default": [0.5, 0.08, 0.06], "min": 0.0, "max": 1.0, "doc": "Colour near the closest approach to z = 0."},
    {"name": "color_r", "type": "color", "default": [0.1, 0.1, 0.15], "min": 0.0, "max": 1.0, "doc": "Colour near the orbit's closest approach to the origin (min r^2)."},
    {"name": "weights", "type": "vec4", "default": [0.9, 0.9, 0.9, 0.0], "min": 0.0, "max": 1.0, "doc": "How strongly each channel (x, y, z, r^2) pulls towards its colour."},
    {"name": "falloff", "type": "float", "default": 10.0, "min": 0.01, "max": 100.0, "doc": "How fast a channel's pull fades with the trap distance."}
  ]
}
*/
vec3 fx_trap_color(vec4 trap, vec3 base, vec3 cx, vec3 cy, vec3 cz, vec3 cr, vec4 w, float k) {
  vec4 near = w * exp(-k * min(trap, vec4(100.0)));
  vec3 col = base;
  col = mix(col, cx, near.x);
  col = mix(col, cy, near.y);
  col = mix(col, cz, near.z);
  col = mix(col, cr, near.w);
  return col;
}

//--- instance
return fx_trap_color(s.trap, $base, $color_x, $color_y, $color_z, $color_r, $weights, $falloff);
