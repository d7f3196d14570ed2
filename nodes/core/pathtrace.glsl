// Monte Carlo helpers of the render node's thin lens and path integrator (a prelude fragment: no
// metadata block). The light nodes read fx_pt_active: while the path integrator asks a light for
// its next-event estimate it is true and the light returns BRDF * incoming light * cos, with a
// shadow ray, instead of its Phong term. So a light stays one GLSL function (Surface, albedo).

// Defined by core/shading.glsl (emitted after this file): a light's shadow ray.
float fx_light_visibility(Surface s, vec3 l, float tmax, int mode, float bias, float k, int steps);

// True while the path integrator evaluates lights (set by the render node around @light).
bool fx_pt_active = false;

// What a hard shadow ray that runs out of march steps reports (fx_shadow_hard, core/shading.glsl):
// lit (1) by default, the seed's behaviour that the direct integrator keeps. The path
// integrator's lights and the volumetric fog set 0 around their shadow rays: a ray still
// creeping along the fractal after its last step is nearly always in a crevice or a cavity, and
// counting it lit leaked light into closed cavities (speckles, and fog shafts inside a Mandelbox
// that more shadow steps made vanish).
float fx_shadow_exhausted = 1.0;

// The material of the surface being shaded, set by the render node before it calls @light:
// GGX roughness (perceptual, squared to alpha), metalness, and the dielectric reflectance at
// normal incidence (F0; 0 = pure Lambert).
float fx_pt_roughness = 0.5;
float fx_pt_metallic = 0.0;
float fx_pt_specular = 0.04;

// The per-pixel, per-sample random state (PCG hash, Jarzynski and Olano 2020), seeded by the
// render node from the pixel and the sample index.
uint fx_rng = 0u;

uint fx_pcg(uint v) {
  uint state = v * 747796405u + 2891336453u;
  uint word = ((state >> ((state >> 28u) + 4u)) ^ state) * 277803737u;
  return (word >> 22u) ^ word;
}

void fx_rng_seed(vec2 pixel, int sample_index) {
  uvec2 q = uvec2(max(pixel, vec2(0.0)));
  fx_rng = fx_pcg(q.x + fx_pcg(q.y + fx_pcg(uint(max(sample_index, 0)))));
}

// A random number in [0, 1), evenly distributed.
float fx_rand() {
  fx_rng = fx_pcg(fx_rng);
  return float(fx_rng >> 8u) * (1.0 / 16777216.0);
}

// Point `index` of the Halton (2, 3) sequence, shifted by `rot` modulo 1 (Cranley-Patterson):
// one low-discrepancy point per pass that each pixel sees shifted, so lens samples converge
// like the pixel jitter without the whole picture sharing one lens position per pass.
vec2 fx_halton23(int index, vec2 rot) {
  vec2 h = vec2(0.0);
  float f = 0.5;
  for (int i = index + 1; i > 0; i /= 2) {
    h.x += f * float(i - 2 * (i / 2));
    f *= 0.5;
  }
  f = 1.0 / 3.0;
  for (int i = index + 1; i > 0; i /= 3) {
    h.y += f * float(i - 3 * (i / 3));
    f /= 3.0;
  }
  return fract(h + rot);
}

// A point of the unit disc (blades < 3) or of the regular polygon with `blades` corners
// inscribed in it, evenly spread over the area, from u in [0, 1)^2; `rotation` turns the polygon (radians).
vec2 fx_lens_point(vec2 u, int blades, float rotation) {
  if (blades < 3) {
    float r = sqrt(u.x), a = 2.0 * FX_PI * u.y;
    return r * vec2(cos(a), sin(a));
  }
  // Pick one of the equal triangles (centre, corner k, corner k + 1), then a point of it.
  float n = float(blades);
  float k = floor(u.x * n);
  float v = u.x * n - k;  // the rest of u.x, again evenly spread over [0, 1)
  float su = sqrt(v);
  float b0 = su * (1.0 - u.y), b1 = su * u.y;  // barycentric weights of the two corners
  float a0 = rotation + 2.0 * FX_PI * k / n, a1 = a0 + 2.0 * FX_PI / n;
  return b0 * vec2(cos(a0), sin(a0)) + b1 * vec2(cos(a1), sin(a1));
}

// An orthonormal basis about the unit vector n (Duff et al. 2017).
mat3 fx_basis(vec3 n) {
  float sg = n.z >= 0.0 ? 1.0 : -1.0;
  float a = -1.0 / (sg + n.z);
  float b = n.x * n.y * a;
  return mat3(vec3(1.0 + sg * n.x * n.x * a, sg * b, -sg * n.x), vec3(b, sg + n.y * n.y * a, -n.y), n);
}

// GGX alpha of the current material (a floor keeps a mirror's D finite in float).
float fx_pt_alpha() { return max(fx_pt_roughness * fx_pt_roughness, 1e-3); }

float fx_ggx_d(float nh, float a2) {
  float k = nh * nh * (a2 - 1.0) + 1.0;
  return a2 / (FX_PI * k * k);
}

// Smith's separable masking-shadowing for GGX, one direction.
float fx_ggx_g1(float nx, float a2) { return 2.0 * nx / (nx + sqrt(a2 + (1.0 - a2) * nx * nx)); }

// The probability of sampling the specular lobe: none for a pure Lambert material.
float fx_pt_spec_prob() {
  if (fx_pt_metallic <= 0.0 && fx_pt_specular <= 0.0) return 0.0;
  return mix(0.5, 1.0, fx_pt_metallic);
}

// BRDF times cos(n, l) for view direction v (towards the eye) and light direction l, albedo from
// the colour node: Lambert weighted by (1 - metallic)(1 - F) plus GGX with Schlick's Fresnel.
vec3 fx_pt_brdf_cos(vec3 n, vec3 v, vec3 l, vec3 albedo) {
  float nl = dot(n, l), nv = dot(n, v);
  if (nl <= 0.0 || nv <= 0.0) return vec3(0.0);
  vec3 f0 = mix(vec3(fx_pt_specular), albedo, fx_pt_metallic);
  vec3 diffuse = albedo * (1.0 - fx_pt_metallic) * (1.0 - f0) / FX_PI;
  if (fx_pt_spec_prob() <= 0.0) return diffuse * nl;
  vec3 h = normalize(v + l);
  float a2 = fx_pt_alpha() * fx_pt_alpha();
  vec3 f = f0 + (1.0 - f0) * pow(1.0 - clamp(dot(v, h), 0.0, 1.0), 5.0);
  float spec = fx_ggx_d(max(dot(n, h), 0.0), a2) * fx_ggx_g1(nl, a2) * fx_ggx_g1(nv, a2) / (4.0 * nl * nv);
  return (diffuse + f * spec) * nl;
}

// The density (solid angle) of fx_pt_sample_dir choosing l.
float fx_pt_pdf(vec3 n, vec3 v, vec3 l) {
  float nl = dot(n, l);
  if (nl <= 0.0) return 0.0;
  float ps = fx_pt_spec_prob();
  float pdf = (1.0 - ps) * nl / FX_PI;
  if (ps > 0.0) {
    vec3 h = normalize(v + l);
    float a2 = fx_pt_alpha() * fx_pt_alpha();
    float nh = max(dot(n, h), 0.0);
    pdf += ps * fx_ggx_d(nh, a2) * nh / (4.0 * max(dot(v, h), 1e-6));
  }
  return pdf;
}

// A bounce direction: a cosine-weighted hemisphere sample or a GGX half-vector reflection,
// chosen at random by fx_pt_spec_prob; the weight is BRDF * cos / pdf of both lobes together.
vec3 fx_pt_sample_dir(vec3 n, vec3 v, vec3 albedo, out vec3 weight) {
  mat3 b = fx_basis(n);
  vec3 l;
  float u1 = fx_rand(), u2 = fx_rand();
  if (fx_rand() < fx_pt_spec_prob()) {
    float a2 = fx_pt_alpha() * fx_pt_alpha();
    float c2 = (1.0 - u1) / (1.0 + (a2 - 1.0) * u1);  // cos^2 of the half vector (GGX)
    float st = sqrt(max(1.0 - c2, 0.0)), phi = 2.0 * FX_PI * u2;
    vec3 h = b * vec3(st * cos(phi), st * sin(phi), sqrt(c2));
    l = reflect(-v, h);
  } else {
    float r = sqrt(u1), phi = 2.0 * FX_PI * u2;
    l = b * vec3(r * cos(phi), r * sin(phi), sqrt(max(1.0 - u1, 0.0)));
  }
  float pdf = fx_pt_pdf(n, v, l);
  weight = pdf > 0.0 ? fx_pt_brdf_cos(n, v, l, albedo) / pdf : vec3(0.0);
  return l;
}

// Next-event estimate of a light seen from s in direction l (towards the light, dist away) with
// irradiance pi * lcol on a surface facing it (so that a white Lambert surface lit head-on
// returns lcol, as the Phong term does): BRDF * cos * pi * lcol, times a hard shadow ray
// (shadows 0 = none) whose effect shadow_strength scales as in the direct integrator.
vec3 fx_pt_light(Surface s, vec3 albedo, vec3 l, float dist, vec3 lcol, int shadows, float shadow_strength,
                 float bias, int steps) {
  vec3 f = fx_pt_brdf_cos(s.n, -s.rd, l, albedo);
  if (f == vec3(0.0)) return vec3(0.0);
  fx_shadow_exhausted = 0.0;
  float vis = fx_light_visibility(s, l, dist, shadows == 0 ? 0 : 1, bias, 1.0, steps);
  fx_shadow_exhausted = 1.0;
  return f * FX_PI * lcol * mix(1.0, vis, shadow_strength);
}
