/* fxnode
{
  "name": "gradient",
  "category": "color",
  "output": "color",
  "doc": "A four-stop colour gradient, t read from a trap channel or another surface value.",
  "params": [
    {"name": "source", "type": "enum", "options": ["trap_x", "trap_y", "trap_z", "trap_w", "steps", "distance", "height", "radius", "normal_y"], "default": "trap_w", "doc": "What drives the colour: an orbit-trap channel, the march steps, the hit distance, height, radius or normal."},
    {"name": "scale", "type": "float", "default": 1.0, "min": -100.0, "max": 100.0, "doc": "The source is multiplied by this..."},
    {"name": "offset", "type": "float", "default": 0.0, "min": -100.0, "max": 100.0, "doc": "...and this is added."},
    {"name": "stops", "type": "vec4", "default": [0.0, 0.33, 0.66, 1.0], "min": 0.0, "max": 1.0, "doc": "Positions of the four stops, increasing."},
    {"name": "color1", "type": "color", "default": [0.05, 0.05, 0.2], "min": 0.0, "max": 1.0, "doc": "Colour at the first stop (and below)."},
    {"name": "color2", "type": "color", "default": [0.2, 0.4, 0.8], "min": 0.0, "max": 1.0, "doc": "Colour at the second stop."},
    {"name": "color3", "type": "color", "default": [0.95, 0.75, 0.4], "min": 0.0, "max": 1.0, "doc": "Colour at the third stop."},
    {"name": "color4", "type": "color", "default": [1.0, 1.0, 0.95], "min": 0.0, "max": 1.0, "doc": "Colour at the last stop (and above)."}
  ]
}
*/
vec3 fx_gradient4(float t, vec4 st, vec3 c1, vec3 c2, vec3 c3, vec3 c4) {
  vec3 col = c1;
  col = mix(col, c2, smoothstep(st.x, max(st.y, st.x + 1e-6), t));
  col = mix(col, c3, smoothstep(st.y, max(st.z, st.y + 1e-6), t));
  col = mix(col, c4, smoothstep(st.z, max(st.w, st.z + 1e-6), t));
  return col;
}

//--- instance
float t = fx_color_source(s, $source) * $scale + $offset;
return fx_gradient4(t, $stops, $color1, $color2, $color3, $color4);
