#version 450 core
// Hand-written Mandelbulb in the style of the seed report (fractal-xplorer): plain sphere
// tracing with an absolute epsilon, central-difference normals (6 DE calls), a hard shadow ray
// towards a Phong point light, orbit-trap colour, gradient sky. The baseline of
// bench/bench_raymarch.cpp; the same scene as graphs/bench/mandelbulb.json. Renderer contract:
// mode 0 traces one sample at gl_FragCoord + fx_offset, mode 1 resolves the accumulated mean.
// Define HW_HITMASK to output white on hit, black on miss.
uniform vec2 fx_resolution;
uniform vec2 fx_offset;
uniform float fx_time;
uniform int fx_frame;
uniform int fx_mode;
uniform sampler2D fx_accum;
layout(location = 0) out vec4 fx_out;

#define MAX_MARCHING_STEPS 128
#define MAX_DIST 50.0
#define EPSILON 0.0005
#define SHADOW_STEPS 96
#define POWER 8.0
#define ITERATIONS 10
#define BAILOUT 2.0

const vec3 cameraPosition = vec3(2.0, 0.9, -1.1);
const vec3 cameraTarget = vec3(0.0);
const float fov = 60.0;
const vec3 lightPosition = vec3(10.0, 10.0, -10.0);
const vec3 lightColor = vec3(1.0, 0.97, 0.9);
const float ambientStrength = 0.12;
const float diffuseStrength = 1.0;
const float specularStrength = 0.3;
const float shininess = 32.0;
const float shadowDiffuse = 0.3;  // 1 - shadow strength
const float shadowBias = 0.002;

vec4 orbitTrap;

float sceneSDF(vec3 p) {
  vec3 z = p;
  float dr = 1.0;
  float r = length(z);
  orbitTrap = vec4(1e10);
  for (int i = 0; i < ITERATIONS; i++) {
    r = length(z);
    if (r > BAILOUT) break;
    float theta = acos(clamp(z.z / max(r, 1e-12), -1.0, 1.0)) * POWER;
    float phi = atan(z.y, z.x) * POWER;
    dr = POWER * pow(r, POWER - 1.0) * dr + 1.0;
    z = pow(r, POWER) * vec3(sin(theta) * cos(phi), sin(theta) * sin(phi), cos(theta)) + p;
    orbitTrap = min(orbitTrap, vec4(abs(z), dot(z, z)));
  }
  r = length(z);
  return 0.5 * log(max(r, 1e-12)) * r / dr;
}

int currentSteps;
bool rayHit;

float rayMarch(vec3 from, vec3 direction, int maxSteps) {
  float totalDistance = 0.0;
  rayHit = false;
  int steps;
  for (steps = 0; steps < maxSteps; steps++) {
    vec3 p = from + totalDistance * direction;
    float distance = sceneSDF(p);
    if (distance < EPSILON) { rayHit = true; break; }
    totalDistance += distance;
    if (totalDistance > MAX_DIST) break;
  }
  currentSteps = steps;
  return totalDistance;
}

vec3 getNormal(vec3 p) {
  vec2 e = vec2(EPSILON, 0.0);
  return normalize(vec3(sceneSDF(p + e.xyy) - sceneSDF(p - e.xyy),
                        sceneSDF(p + e.yxy) - sceneSDF(p - e.yxy),
                        sceneSDF(p + e.yyx) - sceneSDF(p - e.yyx)));
}

vec3 trapColor(vec4 trap) {
  vec4 near = vec4(0.9, 0.9, 0.9, 0.0) * exp(-10.0 * min(trap, vec4(100.0)));
  vec3 col = vec3(0.75, 0.4, 0.12);
  col = mix(col, vec3(0.1, 0.25, 0.6), near.x);
  col = mix(col, vec3(0.85, 0.8, 0.6), near.y);
  col = mix(col, vec3(0.5, 0.08, 0.06), near.z);
  col = mix(col, vec3(0.1, 0.1, 0.15), near.w);
  return col;
}

vec3 getLight(vec3 samplePoint, vec3 rd, vec3 albedo) {
  vec3 toLight = lightPosition - samplePoint;
  float lightDistance = length(toLight);
  vec3 light = toLight / lightDistance;
  vec3 normal = getNormal(samplePoint);
  float dif = clamp(dot(normal, light) * diffuseStrength, 0.0, 1.0);
  vec3 h = normalize(light - rd);
  float spe = specularStrength * pow(clamp(dot(normal, h), 0.0, 1.0), shininess) * step(0.0, dot(normal, light));
  // The hard shadow ray.
  float shade = 1.0;
  float t = 0.0;
  vec3 ro = samplePoint + normal * shadowBias;
  for (int i = 0; i < SHADOW_STEPS; i++) {
    float d = sceneSDF(ro + light * t);
    if (d < EPSILON) { shade = shadowDiffuse; break; }
    t += d;
    if (t > lightDistance) break;
  }
  return albedo * ambientStrength + lightColor * shade * (albedo * dif + vec3(spe));
}

vec3 background(vec3 rd) {
  float k = clamp(0.5 + 0.5 * 1.5 * rd.y, 0.0, 1.0);
  return mix(vec3(0.03, 0.03, 0.05), vec3(0.25, 0.35, 0.55), k);
}

vec3 shade(vec2 fragCoord) {
  vec2 uv = (2.0 * fragCoord - fx_resolution) / fx_resolution.y;
  vec3 f = normalize(cameraTarget - cameraPosition);
  vec3 r = normalize(cross(vec3(0.0, 1.0, 0.0), f));
  vec3 u = cross(f, r);
  float focal = 1.0 / tan(radians(fov) * 0.5);
  vec3 rd = normalize(mat3(r, u, f) * vec3(uv, focal));
  float dist = rayMarch(cameraPosition, rd, MAX_MARCHING_STEPS);
#ifdef HW_HITMASK
  return vec3(rayHit ? 1.0 : 0.0);
#endif
  if (!rayHit) return background(rd);
  vec3 p = cameraPosition + rd * dist;
  sceneSDF(p);
  vec3 albedo = trapColor(orbitTrap);
  return getLight(p, rd, albedo);
}

void main() {
  if (fx_mode == 1) {
    vec4 sum = texelFetch(fx_accum, ivec2(gl_FragCoord.xy), 0);
    fx_out = vec4(pow(clamp(sum.rgb / max(sum.a, 1.0), 0.0, 1.0), vec3(1.0 / 2.2)), 1.0);
    return;
  }
  fx_out = vec4(shade(gl_FragCoord.xy + fx_offset), 1.0);
}
