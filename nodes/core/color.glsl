// Colour helpers shared by the colour and effect nodes (a prelude fragment: no metadata block).

// A scalar read from the surface, for palettes and gradients. src: 0..3 trap channels x, y, z, w;
// 4 march steps (0..1); 5 distance along the ray; 6 height p.y; 7 radius |p|; 8 normal.y.
float fx_color_source(Surface s, int src) {
  if (src == 0) return s.trap.x;
  if (src == 1) return s.trap.y;
  if (src == 2) return s.trap.z;
  if (src == 3) return s.trap.w;
  if (src == 4) return s.steps;
  if (src == 5) return s.t;
  if (src == 6) return s.p.y;
  if (src == 7) return length(s.p);
  return s.n.y;
}

// Hue (0..1 wraps), saturation and value to RGB (smooth, branch free).
vec3 fx_hsv(float h, float sat, float val) {
  vec3 k = clamp(abs(mod(h * 6.0 + vec3(0.0, 4.0, 2.0), 6.0) - 3.0) - 1.0, 0.0, 1.0);
  return val * mix(vec3(1.0), k, sat);
}

// The seed's orbit-trap shade: a trap channel raised to an exponent and scaled, clamped to 0..1.
float fx_trap_shade(vec4 trap, int channel, float gain, float exponent) {
  float v = channel == 0 ? trap.x : (channel == 1 ? trap.y : (channel == 2 ? trap.z : trap.w));
  return clamp(gain * pow(clamp(v, 0.0, 1e4), exponent), 0.0, 1.0);
}
