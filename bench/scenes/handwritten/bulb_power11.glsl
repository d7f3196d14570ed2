// bench/scenes/bulb_power11.json by hand: power-11 Mandelbulb, palette by radius, hard shadow, step AO.
#define MAX_STEPS 128
#define MAX_DIST 50.0
#define EPSILON 0.0005
const vec3 camPos = vec3(0.4, 2.0, -1.9);
const vec3 camTarget = vec3(0.0);
const float FOV = 60.0;

float sceneSDF(vec3 p) { return mandelbulbDE(p, 11.0, 8); }
vec3 surfaceColor(vec3 p, vec4 trap) { return cosinePalette(2.0 * length(p)); }
vec3 lighting(vec3 p, vec3 n, vec3 rd, vec3 albedo) { return phongLight(p, n, rd, albedo, 0.12, 0.3, 32.0, 0.7, 0.0); }
vec3 background(vec3 rd) { return skyGradient(rd); }
vec3 effects(vec3 col, bool hit, float t, float steps) {
  return hit ? col * clamp(1.0 - pow(steps, 0.8), 0.0, 1.0) : col;
}
