// bench/scenes/bulb_glow_fog.json by hand: power-8 Mandelbulb, trap colour, hard shadow, glow, step AO, fog.
#define MAX_STEPS 128
#define MAX_DIST 50.0
#define EPSILON 0.0005
const vec3 camPos = vec3(2.2, 1.1, -1.6);
const vec3 camTarget = vec3(0.0);
const float FOV = 60.0;

float sceneSDF(vec3 p) { return mandelbulbDE(p, 8.0, 10); }
vec3 surfaceColor(vec3 p, vec4 trap) { return trapColor(trap); }
vec3 lighting(vec3 p, vec3 n, vec3 rd, vec3 albedo) { return phongLight(p, n, rd, albedo, 0.12, 0.3, 32.0, 0.7, 0.0); }
vec3 background(vec3 rd) { return skyGradient(rd); }
vec3 effects(vec3 col, bool hit, float t, float steps) {
  if (!hit) return mix(col, vec3(1.0, 0.6, 0.25), clamp(1.5 * steps * steps, 0.0, 1.0));
  col *= clamp(1.0 - pow(steps, 0.8), 0.0, 1.0);
  return fog(col, t, vec3(0.25, 0.3, 0.4), 0.1, 1.0);
}
