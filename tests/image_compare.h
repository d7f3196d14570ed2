// SPDX-License-Identifier: MIT
#pragma once
// Image comparison for render tests: a tolerance that a wrong picture cannot pass (mean absolute
// error AND the fraction of pixels off by more than a threshold), failures that say where the
// images differ and leave the actual and a difference image on disk, and golden references
// under tests/golden/ that FX_UPDATE_GOLDEN=1 regenerates deliberately.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <sstream>
#include <string>

#include "fx/image.h"
#include "fx/image_io.h"

namespace fx::test {

struct ImageTolerance {
  double max_mean_abs_error = 0.01;  // over all pixels and RGB channels, in display units 0..1
  double pixel_threshold = 0.1;      // a pixel is "off" when any channel differs by more
  double max_fraction_off = 0.005;   // at most this fraction of pixels may be off
};

struct ImageDifference {
  double mean_abs_error = 0.0;
  double fraction_off = 0.0;
  double worst = 0.0;
  int worst_x = -1, worst_y = -1;
  int off_min_x = 0, off_min_y = 0, off_max_x = -1, off_max_y = -1;  // box around the pixels off
};

inline ImageDifference measure_difference(const Image& a, const Image& b, double pixel_threshold) {
  ImageDifference d;
  double sum = 0.0;
  long long off = 0;
  d.off_min_x = a.width;
  d.off_min_y = a.height;
  for (int y = 0; y < a.height; ++y) {
    for (int x = 0; x < a.width; ++x) {
      const float* pa = a.pixel(x, y);
      const float* pb = b.pixel(x, y);
      double pixel_worst = 0.0;
      for (int c = 0; c < 3; ++c) {
        const double e = std::abs(static_cast<double>(pa[c]) - static_cast<double>(pb[c]));
        sum += e;
        pixel_worst = std::max(pixel_worst, e);
      }
      if (pixel_worst > d.worst) {
        d.worst = pixel_worst;
        d.worst_x = x;
        d.worst_y = y;
      }
      if (pixel_worst > pixel_threshold) {
        ++off;
        d.off_min_x = std::min(d.off_min_x, x);
        d.off_min_y = std::min(d.off_min_y, y);
        d.off_max_x = std::max(d.off_max_x, x);
        d.off_max_y = std::max(d.off_max_y, y);
      }
    }
  }
  const double pixels = static_cast<double>(a.width) * static_cast<double>(a.height);
  d.mean_abs_error = pixels > 0 ? sum / (3.0 * pixels) : 0.0;
  d.fraction_off = pixels > 0 ? static_cast<double>(off) / pixels : 0.0;
  return d;
}

// Peak signal-to-noise ratio of b against a over RGB, in dB, for values in 0..1: infinity for
// identical pictures (the composed fractals against their monolithic nodes must be).
inline double psnr(const Image& a, const Image& b) {
  double sum = 0.0;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x)
      for (int c = 0; c < 3; ++c) {
        const double e = static_cast<double>(a.pixel(x, y)[c]) - static_cast<double>(b.pixel(x, y)[c]);
        sum += e * e;
      }
  const double mse = sum / (3.0 * static_cast<double>(a.width) * static_cast<double>(a.height));
  return mse == 0.0 ? std::numeric_limits<double>::infinity() : 10.0 * std::log10(1.0 / mse);
}

// |a - b| amplified so that small errors show, alpha 1.
inline Image difference_image(const Image& a, const Image& b, float gain = 4.0f) {
  Image diff(a.width, a.height);
  for (size_t i = 0; i < diff.rgba.size(); i += 4) {
    for (size_t c = 0; c < 3; ++c) diff.rgba[i + c] = std::min(1.0f, gain * std::abs(a.rgba[i + c] - b.rgba[i + c]));
    diff.rgba[i + 3] = 1.0f;
  }
  return diff;
}

// Where failing comparisons leave their images: the test's working folder (the build tree).
inline std::filesystem::path failure_folder() {
  std::filesystem::path dir = std::filesystem::current_path() / "image-failures";
  std::filesystem::create_directories(dir);
  return dir;
}

// Compares `actual` with `expected`; on failure writes <name>.actual.png, <name>.expected.png
// and <name>.diff.png and says how and where they differ.
inline ::testing::AssertionResult images_similar(const Image& actual, const Image& expected, const std::string& name,
                                                 const ImageTolerance& tolerance = {}) {
  if (actual.width != expected.width || actual.height != expected.height) {
    return ::testing::AssertionFailure() << name << ": size " << actual.width << "x" << actual.height << ", expected "
                                         << expected.width << "x" << expected.height;
  }
  const ImageDifference d = measure_difference(actual, expected, tolerance.pixel_threshold);
  if (d.mean_abs_error <= tolerance.max_mean_abs_error && d.fraction_off <= tolerance.max_fraction_off) {
    return ::testing::AssertionSuccess();
  }
  const std::filesystem::path dir = failure_folder();
  write_image(actual, dir / (name + ".actual.png"), ImageFormat::Png);
  write_image(expected, dir / (name + ".expected.png"), ImageFormat::Png);
  write_image(difference_image(actual, expected), dir / (name + ".diff.png"), ImageFormat::Png);
  std::ostringstream why;
  why << name << ": mean abs error " << d.mean_abs_error << " (allowed " << tolerance.max_mean_abs_error << "), "
      << 100.0 * d.fraction_off << "% of pixels off by > " << tolerance.pixel_threshold << " (allowed "
      << 100.0 * tolerance.max_fraction_off << "%)";
  if (d.off_max_x >= 0) {
    why << "; pixels off within x " << d.off_min_x << ".." << d.off_max_x << ", y " << d.off_min_y << ".."
        << d.off_max_y << " (y from the top)";
  }
  if (d.worst_x >= 0) {
    const float* a = actual.pixel(d.worst_x, d.worst_y);
    const float* e = expected.pixel(d.worst_x, d.worst_y);
    why << "; worst at (" << d.worst_x << ", " << d.worst_y << "): actual (" << a[0] << ", " << a[1] << ", " << a[2]
        << ") expected (" << e[0] << ", " << e[1] << ", " << e[2] << ")";
  }
  why << "; images in " << dir.string();
  return ::testing::AssertionFailure() << why.str();
}

inline bool updating_goldens() {
  const char* flag = std::getenv("FX_UPDATE_GOLDEN");
  return flag != nullptr && std::string(flag) == "1";
}

#ifdef FX_SOURCE_DIR
inline std::filesystem::path golden_folder() { return std::filesystem::path(FX_SOURCE_DIR) / "tests" / "golden"; }

// An example graph's golden: graphs/<folder>/<name>.json -> "<folder>-<name>" (test_render_golden,
// and the inlined examples of test_inline_nodes that must draw the same).
inline std::string example_golden_name(const std::filesystem::path& graph) {
  const std::filesystem::path rel = std::filesystem::relative(graph, std::filesystem::path(FX_SOURCE_DIR) / "graphs");
  return rel.parent_path().string() + "-" + rel.stem().string();
}

// Compares with tests/golden/<name>.png. With FX_UPDATE_GOLDEN=1 the reference is (re)written
// from `actual` instead: regenerate deliberately, then look at the new images before committing.
inline ::testing::AssertionResult matches_golden(const Image& actual, const std::string& name,
                                                 const ImageTolerance& tolerance = {}) {
  const std::filesystem::path reference = golden_folder() / (name + ".png");
  if (updating_goldens()) {
    std::filesystem::create_directories(reference.parent_path());
    write_image(actual, reference, ImageFormat::Png);
    return ::testing::AssertionSuccess() << "wrote " << reference.string();
  }
  if (!std::filesystem::exists(reference)) {
    return ::testing::AssertionFailure() << "no golden image " << reference.string()
                                         << "; run the test with FX_UPDATE_GOLDEN=1 to create it";
  }
  // The reference went through 8-bit PNG: compare against the same quantisation of actual, so
  // that only real differences count.
  Image quantised = actual;
  for (float& v : quantised.rgba) v = std::round(std::clamp(v, 0.0f, 1.0f) * 255.0f) / 255.0f;
  return images_similar(quantised, read_image(reference), name, tolerance);
}
#endif

}  // namespace fx::test
