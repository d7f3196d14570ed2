// The shared helpers of the hand-written scene shaders (bench/scenes/handwritten/<scene>.glsl):
// a plain seed-style renderer as one would write it on Shadertoy. bench_scenes runs
// common.glsl + <scene>.glsl + main.glsl, wrapped the way Shadertoy wraps a body
// (fx::wrap_shadertoy). Here: a Phong point light with a hard or soft shadow ray (absolute
// epsilon, no bound), the trap colour, cosine palette, sky gradient and fog of the node library.
// The scene file defines the march limits, camera, DE (sceneSDF, with its global orbitTrap),
// colour, light, background and effects.

float sceneSDF(vec3 p);

vec4 orbitTrap;

// The Mandelbulb's DE (White, Nylander): z = z^power + p, bailout 2.
float mandelbulbDE(vec3 p, float power, int iterations) {
  vec3 z = p;
  float dr = 1.0;
  float r = length(z);
  orbitTrap = vec4(1e10);
  for (int i = 0; i < iterations; i++) {
    r = length(z);
    if (r > 2.0) break;
    float theta = acos(clamp(z.z / max(r, 1e-12), -1.0, 1.0)) * power;
    float phi = atan(z.y, z.x) * power;
    dr = power * pow(r, power - 1.0) * dr + 1.0;
    z = pow(r, power) * vec3(sin(theta) * cos(phi), sin(theta) * sin(phi), cos(theta)) + p;
    orbitTrap = min(orbitTrap, vec4(abs(z), dot(z, z)));
  }
  r = length(z);
  return 0.5 * log(max(r, 1e-12)) * r / dr;
}

// The Mandelbox's DE (Lowe): box fold at 1, sphere fold (min r^2, fixed r^2 1), z = scale z + p, 12 iterations.
float mandelboxDE(vec3 p, float scale, float minRadius2) {
  vec3 z = p;
  float dr = 1.0;
  orbitTrap = vec4(1e10);
  for (int i = 0; i < 12; i++) {
    z = clamp(z, -1.0, 1.0) * 2.0 - z;
    float r2 = dot(z, z);
    if (r2 < minRadius2) {
      z *= 1.0 / minRadius2;
      dr *= 1.0 / minRadius2;
    } else if (r2 < 1.0) {
      z *= 1.0 / r2;
      dr *= 1.0 / r2;
    }
    z = scale * z + p;
    dr = dr * abs(scale) + 1.0;
    orbitTrap = min(orbitTrap, vec4(abs(z), dot(z, z)));
  }
  return length(z) / abs(dr);
}

const vec3 lightPosition = vec3(10.0, 10.0, -10.0);
const vec3 lightColor = vec3(1.0, 0.97, 0.9);
const float shadowBias = 0.002;
const float shadowEpsilon = 0.0005;
#define SHADOW_STEPS 96

float hardShadow(vec3 ro, vec3 rd, float tmax) {
  float t = 0.0;
  for (int i = 0; i < SHADOW_STEPS; i++) {
    float d = sceneSDF(ro + rd * t);
    if (d < shadowEpsilon) return 0.0;
    t += d;
    if (t > tmax) break;
  }
  return 1.0;
}

// Quilez's soft shadow with the improved penumbra estimate.
float softShadow(vec3 ro, vec3 rd, float tmax, float k) {
  float res = 1.0;
  float t = 0.0;
  float ph = 1e10;
  for (int i = 0; i < SHADOW_STEPS; i++) {
    float h = sceneSDF(ro + rd * t);
    if (h < shadowEpsilon) return 0.0;
    float y = h * h / (2.0 * ph);
    float d = sqrt(max(h * h - y * y, 0.0));
    res = min(res, k * d / max(t - y, 1e-6));
    if (res < 0.001) return 0.0;
    ph = h;
    t += h;
    if (t > tmax) break;
  }
  return clamp(res, 0.0, 1.0);
}

// Phong: ambient + shadowed diffuse and specular. softness 0 casts a hard shadow.
vec3 phongLight(vec3 p, vec3 n, vec3 rd, vec3 albedo, float ambient, float specular, float shininess,
                float shadowStrength, float softness) {
  vec3 toLight = lightPosition - p;
  float dist = length(toLight);
  vec3 l = toLight / dist;
  vec3 ro = p + n * shadowBias;
  float vis = softness > 0.0 ? softShadow(ro, l, dist, softness) : hardShadow(ro, l, dist);
  float dif = clamp(dot(n, l), 0.0, 1.0);
  vec3 h = normalize(l - rd);
  float spe = specular * pow(clamp(dot(n, h), 0.0, 1.0), shininess) * step(0.0, dot(n, l));
  float shade = mix(1.0, vis, shadowStrength);
  return albedo * ambient + lightColor * shade * (albedo * dif + vec3(spe));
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

vec3 cosinePalette(float t) {
  return clamp(vec3(0.5) + vec3(0.5) * cos(6.28318530718 * (t + vec3(0.0, 0.33, 0.67))), 0.0, 1.0);
}

vec3 skyGradient(vec3 rd) {
  float k = clamp(0.5 + 0.75 * rd.y, 0.0, 1.0);
  return mix(vec3(0.03, 0.03, 0.05), vec3(0.25, 0.35, 0.55), k);
}

vec3 fog(vec3 col, float t, vec3 fogColor, float density, float start) {
  return mix(col, fogColor, 1.0 - exp(-density * max(t - start, 0.0)));
}

