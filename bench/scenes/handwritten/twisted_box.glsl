// bench/scenes/twisted_box.json by hand: a Mandelbox turned 20 degrees about y in every iteration, scale -1.5.
#define MAX_STEPS 128
#define MAX_DIST 50.0
#define EPSILON 0.0005
const vec3 camPos = vec3(5.0, 3.5, -6.5);
const vec3 camTarget = vec3(0.0);
const float FOV = 60.0;

float sceneSDF(vec3 p) {
  float a = radians(20.0);
  mat3 rot = mat3(cos(a), 0.0, -sin(a), 0.0, 1.0, 0.0, sin(a), 0.0, cos(a));
  vec3 z = p;
  float dr = 1.0;
  orbitTrap = vec4(1e10);
  for (int i = 0; i < 14; i++) {
    z = clamp(z, -1.0, 1.0) * 2.0 - z;
    float r2 = dot(z, z);
    if (r2 < 0.25) {
      z *= 4.0;
      dr *= 4.0;
    } else if (r2 < 1.0) {
      z *= 1.0 / r2;
      dr *= 1.0 / r2;
    }
    z = rot * z;
    z = -1.5 * z + p;
    dr = dr * 1.5 + 1.0;
    orbitTrap = min(orbitTrap, vec4(abs(z), dot(z, z)));
  }
  return 0.9 * length(z) / abs(dr);
}

vec3 surfaceColor(vec3 p, vec4 trap) { return cosinePalette(0.4 * length(p)); }
vec3 lighting(vec3 p, vec3 n, vec3 rd, vec3 albedo) { return phongLight(p, n, rd, albedo, 0.12, 0.3, 32.0, 0.7, 12.0); }
vec3 background(vec3 rd) { return skyGradient(rd); }
vec3 effects(vec3 col, bool hit, float t, float steps) { return col; }
