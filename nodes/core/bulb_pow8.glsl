// The triplex power z^8 without trigonometry (a prelude fragment: no metadata block), for the
// Mandelbulb node and the bulb_power fold step when their power is 8 (a constant once baked, so
// the driver drops the other branch). Quilez's polynomial form, with his axes (polar y, azimuth
// atan(x, z)) mapped onto ours (polar z, azimuth atan(y, x)): the same value as
// r^8 (sin 8t cos 8f, sin 8t sin 8f, cos 8t), multiplied out, for none of acos, atan, pow, sin, cos.
vec3 fx_triplex_pow8(vec3 v) {
  float x = v.y, y = v.z, z = v.x;
  float x2 = x * x, y2 = y * y, z2 = z * z;
  float x4 = x2 * x2, y4 = y2 * y2, z4 = z2 * z2;
  float k3 = x2 + z2;
  // On the polar axis (k3 = 0) every term that k2 multiplies is 0 too; the floor keeps it finite.
  float k2 = inversesqrt(max(k3 * k3 * k3 * k3 * k3 * k3 * k3, 1e-30));
  float k1 = x4 + y4 + z4 - 6.0 * y2 * z2 - 6.0 * x2 * y2 + 2.0 * z2 * x2;
  float k4 = x2 - y2 + z2;
  return vec3(-8.0 * y * k4 * (x4 * x4 - 28.0 * x4 * x2 * z2 + 70.0 * x4 * z4 - 28.0 * x2 * z2 * z4 + z4 * z4) * k1 * k2,
              64.0 * x * y * z * (x2 - z2) * k4 * (x4 - 6.0 * x2 * z2 + z4) * k1 * k2,
              -16.0 * y2 * k3 * k4 * k4 + k1 * k1);
}
