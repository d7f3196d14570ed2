// SPDX-License-Identifier: MIT
#include "gl/tile_noise.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "fx/renderer.h"

namespace fx::gl {

double tile_noise(const std::vector<float>& sums, const std::vector<float>& squares) {
  double worst = 0.0;
  const size_t n = std::min(sums.size(), squares.size());
  for (size_t i = 0; i + 3 < n; i += 4) {
    const double count = sums[i + 3];
    if (count < 2.0) return std::numeric_limits<double>::infinity();
    const double mean = (0.2126 * sums[i] + 0.7152 * sums[i + 1] + 0.0722 * sums[i + 2]) / count;
    // E[L^2] - m^2 can come out a rounding error below 0 for a constant pixel.
    const double variance = std::max(0.0, squares[i + 3] / count - mean * mean) * count / (count - 1.0);
    worst = std::max(worst, std::sqrt(variance / count) / (std::abs(mean) + kNoiseFloor));
  }
  return worst;
}

}  // namespace fx::gl
