// SPDX-License-Identifier: MIT
#pragma once
// Adaptive sampling's stopping rule (RenderSettings::noise, `render --noise T`), without GL: the
// noise of a tile from its accumulation (per pixel: sum of samples, count in alpha) and the
// squares beside it (alpha: sum of squared luminances).
#include <vector>

namespace fx::gl {

// Per pixel, with n samples of luminance L (Rec. 709 weights of the linear colour), mean m and
// unbiased sample variance s^2: the standard error of the mean relative to it,
// sqrt(s^2 / n) / (m + kNoiseFloor). The tile's noise is its noisiest pixel's. Infinite while a
// pixel has fewer than 2 samples (no variance yet).
double tile_noise(const std::vector<float>& sums, const std::vector<float>& squares);

}  // namespace fx::gl
