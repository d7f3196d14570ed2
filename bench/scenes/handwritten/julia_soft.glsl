// bench/scenes/julia_soft.json by hand: the seed's quaternion Julia set, trap colour, soft shadow.
#define MAX_STEPS 128
#define MAX_DIST 50.0
#define EPSILON 0.0005
const vec3 camPos = vec3(1.4, 1.0, -2.0);
const vec3 camTarget = vec3(0.0);
const float FOV = 60.0;

float sceneSDF(vec3 p) {
  const vec4 c = vec4(0.3);
  vec4 q = vec4(p, 0.0);
  float md2 = 1.0;
  float mq2 = dot(q, q);
  orbitTrap = vec4(1e10);
  for (int i = 0; i < 11; i++) {
    md2 *= 4.0 * mq2;
    q = vec4(q.x * q.x - dot(q.yzw, q.yzw), 2.0 * q.x * q.yzw) + c;
    orbitTrap = min(orbitTrap, vec4(abs(q.xyz), dot(q.xyz, q.xyz)));
    mq2 = dot(q, q);
    if (mq2 > 4.0) break;
  }
  return 0.25 * sqrt(mq2 / md2) * log(max(mq2, 1e-12));
}

vec3 surfaceColor(vec3 p, vec4 trap) { return trapColor(trap); }
vec3 lighting(vec3 p, vec3 n, vec3 rd, vec3 albedo) { return phongLight(p, n, rd, albedo, 0.12, 0.3, 32.0, 0.7, 16.0); }
vec3 background(vec3 rd) { return skyGradient(rd); }
vec3 effects(vec3 col, bool hit, float t, float steps) { return col; }
