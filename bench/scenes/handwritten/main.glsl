// The march and the pixel of the hand-written scene shaders (see common.glsl): plain sphere
// tracing with an absolute epsilon from the camera (no bound, no relaxation), central-difference
// normals (6 DE calls), gamma 2.2. Define HW_HITMASK for white on hit, black on miss.

float rayMarch(vec3 ro, vec3 rd, out bool hit, out float steps) {
  float t = 0.0;
  hit = false;
  int i;
  for (i = 0; i < MAX_STEPS; i++) {
    float d = sceneSDF(ro + rd * t);
    if (d < EPSILON) { hit = true; break; }
    t += d;
    if (t > MAX_DIST) break;
  }
  steps = float(i) / float(MAX_STEPS);
  return t;
}

vec3 getNormal(vec3 p) {
  vec2 e = vec2(EPSILON, 0.0);
  return normalize(vec3(sceneSDF(p + e.xyy) - sceneSDF(p - e.xyy),
                        sceneSDF(p + e.yxy) - sceneSDF(p - e.yxy),
                        sceneSDF(p + e.yyx) - sceneSDF(p - e.yyx)));
}

void mainImage(out vec4 fragColor, in vec2 fragCoord) {
  vec2 uv = (2.0 * fragCoord - iResolution.xy) / iResolution.y;
  vec3 f = normalize(camTarget - camPos);
  vec3 r = normalize(cross(vec3(0.0, 1.0, 0.0), f));
  vec3 u = cross(f, r);
  float focal = 1.0 / tan(radians(FOV) * 0.5);
  vec3 rd = normalize(mat3(r, u, f) * vec3(uv, focal));
  bool hit;
  float steps;
  float t = rayMarch(camPos, rd, hit, steps);
#ifdef HW_HITMASK
  fragColor = vec4(vec3(hit ? 1.0 : 0.0), 1.0);
  return;
#endif
  vec3 col;
  if (hit) {
    vec3 p = camPos + rd * t;
    sceneSDF(p);
    vec4 trap = orbitTrap;
    vec3 n = getNormal(p);
    col = lighting(p, n, rd, surfaceColor(p, trap));
  } else {
    col = background(rd);
  }
  col = effects(col, hit, t, steps);
  fragColor = vec4(pow(clamp(col, 0.0, 1.0), vec3(1.0 / 2.2)), 1.0);
}
