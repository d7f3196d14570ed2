// SPDX-License-Identifier: MIT
#pragma once
// What the march did over a picture, from the glsl target's stats mode (RenderSettings::stats,
// fx_mode 3: per pixel camera-ray steps, shadow-ray steps, steps the cone pre-pass saved, flags).
// `render --bench` prints it; the numbers are counted by the shader, not estimated.
#include <cstdio>
#include <string>

#include "fx/image.h"

namespace fx {

struct RenderStats {
  long long pixels = 0;
  double camera_steps = 0.0;  // mean per pixel, the steps the cone saved included
  double shadow_steps = 0.0;  // mean per pixel
  double cone_saved = 0.0;    // mean per pixel of the camera-ray steps the cone pre-pass took for it
  double hit_share = 0.0;     // camera rays that hit
  double bound_share = 0.0;   // of the rays that miss: stopped by the scene's bound (missed or left it)
  double cone_share = 0.0;    // camera rays the pre-pass started past the camera's bound entry
};

// `stats` is a one-sample stats render (flags 1 hit, 2 missed the bound, 4 left it early).
inline RenderStats summarise_stats(const Image& stats) {
  RenderStats s;
  long long hits = 0, bounded = 0, coned = 0;
  for (int y = 0; y < stats.height; ++y)
    for (int x = 0; x < stats.width; ++x) {
      const float* p = stats.pixel(x, y);
      const int flags = static_cast<int>(p[3] + 0.5f);
      s.camera_steps += p[0];
      s.shadow_steps += p[1];
      s.cone_saved += p[2];
      hits += flags == 1;
      bounded += flags == 2 || flags == 4;
      coned += p[2] > 0.0f;
    }
  s.pixels = static_cast<long long>(stats.width) * stats.height;
  if (s.pixels == 0) return s;
  const double n = static_cast<double>(s.pixels);
  s.camera_steps /= n;
  s.shadow_steps /= n;
  s.cone_saved /= n;
  s.hit_share = static_cast<double>(hits) / n;
  s.cone_share = static_cast<double>(coned) / n;
  const long long misses = s.pixels - hits;
  s.bound_share = misses > 0 ? static_cast<double>(bounded) / static_cast<double>(misses) : 0.0;
  return s;
}

inline std::string stats_line(const RenderStats& s) {
  char line[512];
  std::snprintf(line, sizeof line,
                "march: %.1f camera-ray steps per pixel (%.1f of them saved by the cone pre-pass, on %.1f%% of "
                "the rays), %.1f shadow-ray steps per pixel; %.1f%% of the rays hit, %.1f%% of the misses stopped "
                "by the scene's bound",
                s.camera_steps, s.cone_saved, 100.0 * s.cone_share, s.shadow_steps, 100.0 * s.hit_share,
                100.0 * s.bound_share);
  return line;
}

}  // namespace fx
