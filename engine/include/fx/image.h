// SPDX-License-Identifier: MIT
#pragma once
// A rendered picture in memory: what the renderer produces and the image writers consume.
#include <cstddef>
#include <vector>

namespace fx {

struct Image {
  int width = 0;
  int height = 0;
  // RGBA floats, row-major, row 0 = the top. Display values (tone mapped, gamma corrected, 0..1)
  // as the renderer delivers them, or the linear mean with RenderSettings::linear (EXR).
  std::vector<float> rgba;

  Image() = default;
  Image(int w, int h) : width(w), height(h), rgba(static_cast<size_t>(w) * static_cast<size_t>(h) * 4, 0.0f) {}

  float* pixel(int x, int y) {
    return rgba.data() + (static_cast<size_t>(y) * static_cast<size_t>(width) + static_cast<size_t>(x)) * 4;
  }
  const float* pixel(int x, int y) const {
    return rgba.data() + (static_cast<size_t>(y) * static_cast<size_t>(width) + static_cast<size_t>(x)) * 4;
  }
};

}  // namespace fx
