// bench/scenes/box_palette_fog.json by hand: scale-2.5 Mandelbox, cosine palette, hard shadow, step AO, fog.
#define MAX_STEPS 128
#define MAX_DIST 50.0
#define EPSILON 0.0005
const vec3 camPos = vec3(7.0, 5.0, -10.0);
const vec3 camTarget = vec3(0.0);
const float FOV = 60.0;

float sceneSDF(vec3 p) { return mandelboxDE(p, 2.5, 0.25); }
vec3 surfaceColor(vec3 p, vec4 trap) { return cosinePalette(0.5 * trap.w); }
vec3 lighting(vec3 p, vec3 n, vec3 rd, vec3 albedo) { return phongLight(p, n, rd, albedo, 0.12, 0.3, 32.0, 0.7, 0.0); }
vec3 background(vec3 rd) { return vec3(0.2, 0.22, 0.28); }
vec3 effects(vec3 col, bool hit, float t, float steps) {
  if (!hit) return col;
  col *= clamp(1.0 - pow(steps, 0.8), 0.0, 1.0);
  return fog(col, t, vec3(0.2, 0.22, 0.28), 0.04, 0.0);
}
