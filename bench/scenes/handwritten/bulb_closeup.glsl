// bench/scenes/bulb_closeup.json by hand: power-8 Mandelbulb seen from close by, trap colour, hard shadow.
#define MAX_STEPS 128
#define MAX_DIST 50.0
#define EPSILON 0.0005
const vec3 camPos = vec3(0.55, 0.5, -1.05);
const vec3 camTarget = vec3(0.15, 0.2, -0.55);
const float FOV = 60.0;

float sceneSDF(vec3 p) { return mandelbulbDE(p, 8.0, 10); }
vec3 surfaceColor(vec3 p, vec4 trap) { return trapColor(trap); }
vec3 lighting(vec3 p, vec3 n, vec3 rd, vec3 albedo) { return phongLight(p, n, rd, albedo, 0.12, 0.3, 32.0, 0.7, 0.0); }
vec3 background(vec3 rd) { return skyGradient(rd); }
vec3 effects(vec3 col, bool hit, float t, float steps) { return col; }
