// bench/scenes/bulb_box_hybrid.json by hand: a bulb-box hybrid (power-8 bulb step, + c, box fold), soft shadow.
#define MAX_STEPS 128
#define MAX_DIST 50.0
#define EPSILON 0.0005
const vec3 camPos = vec3(1.9, 1.2, -1.9);
const vec3 camTarget = vec3(0.0);
const float FOV = 60.0;

float sceneSDF(vec3 p) {
  vec3 z = p;
  float dr = 1.0;
  orbitTrap = vec4(1e10);
  for (int i = 0; i < 8; i++) {
    float r = length(z);
    float theta = acos(clamp(z.z / max(r, 1e-12), -1.0, 1.0)) * 8.0;
    float phi = atan(z.y, z.x) * 8.0;
    dr = 8.0 * pow(r, 7.0) * dr + 1.0;
    z = pow(r, 8.0) * vec3(sin(theta) * cos(phi), sin(theta) * sin(phi), cos(theta)) + p;
    z = clamp(z, -1.0, 1.0) * 2.0 - z;
    orbitTrap = min(orbitTrap, vec4(abs(z), dot(z, z)));
    if (dot(z, z) > 16.0) break;
  }
  float r = length(z);
  return 0.6 * 0.5 * log(max(r, 1e-12)) * r / abs(dr);
}

vec3 surfaceColor(vec3 p, vec4 trap) { return trapColor(trap); }
vec3 lighting(vec3 p, vec3 n, vec3 rd, vec3 albedo) { return phongLight(p, n, rd, albedo, 0.12, 0.3, 32.0, 0.7, 12.0); }
vec3 background(vec3 rd) { return skyGradient(rd); }
vec3 effects(vec3 col, bool hit, float t, float steps) { return col; }
