/* fxnode
{
  "name": "normal_ao",
  "category": "effect",
  "output": "effect",
  "doc": "Ambient occlusion sampled along the normal (Quilez): compares the field with the distance from the surface.",
  "inputs": [
    {"name": "prev", "type": "effect", "optional": true, "doc": "The effect applied before this one (chain effects here)."}
  ],
  "params": [
    {"name": "samples", "type": "int", "default": 5, "min": 1, "max": 16, "doc": "Field samples along the normal."},
    {"name": "distance", "type": "float", "default": 0.1, "min": 0.0001, "max": 10.0, "doc": "Distance of the farthest sample."},
    {"name": "strength", "type": "float", "default": 3.0, "min": 0.0, "max": 20.0, "doc": "How dark occluded places get."}
  ]
}
*/
float fx_normal_ao(Surface s, int samples, float dist, float strength) {
  float occ = 0.0;
  float w = 1.0;
  for (int i = 1; i <= samples; i++) {
    float h = dist * float(i) / float(samples);
    occ += (h - fx_scene(s.p + s.n * h).d) * w;
    w *= 0.85;
  }
  return clamp(1.0 - strength * occ / float(samples) * 5.0 / max(dist * 10.0, 1e-6), 0.0, 1.0);
}

//--- instance
vec3 c = @prev(col, s);
if (!s.hit) return c;
return c * fx_normal_ao(s, $samples, $distance, $strength);
