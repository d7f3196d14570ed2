// SPDX-License-Identifier: MIT
#pragma once
// The passes `render --passes` writes into a multi-layer EXR, and the AOV values the renderer
// accumulates for them (RenderSettings::aovs: the glsl target's mode 4, one draw per sample
// beside the beauty's, with the same jitter and lens point, so edges are anti-aliased alike).
#include <cstddef>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace fx {

enum class RenderPass { Beauty, Z, Normal, Albedo, Position, Steps, Alpha };

struct RenderPassInfo {
  RenderPass pass;
  std::string_view name;  // the --passes word
  // The EXR channels, as Nuke and Blender name a layer's channels ("R", "N.X", ...).
  std::span<const std::string_view> channels;
  std::string_view doc;
};

// Every pass, in the order the file holds them.
std::span<const RenderPassInfo> render_passes();
// "beauty, z, n, albedo, p, steps, alpha", for messages and help.
std::string render_pass_names();

// A set of passes, bit i for RenderPass i.
using PassSet = unsigned;
constexpr PassSet pass_bit(RenderPass pass) { return 1u << static_cast<unsigned>(pass); }
inline constexpr PassSet kBeautyOnly = pass_bit(RenderPass::Beauty);

// "beauty,z,n": throws std::invalid_argument with a one-line message naming the unknown word
// and the valid ones (an empty list is unknown too).
PassSet parse_passes(std::string_view list);

// What the AOV draws give a pixel, 12 floats: the mean over the samples that hit of the world
// normal (renormalised), depth along the view axis, world position and albedo; the hit coverage
// (hits / samples) and the mean camera-ray march steps over all samples. A pixel no sample hit
// has depth kMissDepth and zero normal, position and albedo.
enum AovChannel : int {
  kAovNormal = 0,  // 3 channels
  kAovDepth = 3,
  kAovPosition = 4,  // 3 channels
  kAovCoverage = 7,
  kAovAlbedo = 8,  // 3 channels
  kAovSteps = 11,
  kAovChannels = 12
};
// The depth of a miss: large and finite, as Blender writes the background's Z (an infinity
// upsets some compositing nodes).
inline constexpr float kMissDepth = 1e10f;

struct AovImage {
  int width = 0;
  int height = 0;
  std::vector<float> values;  // kAovChannels per pixel, row-major, row 0 = the top

  AovImage() = default;
  AovImage(int w, int h)
      : width(w), height(h), values(static_cast<size_t>(w) * static_cast<size_t>(h) * kAovChannels, 0.0f) {}
  float* pixel(int x, int y) {
    return values.data() +
           (static_cast<size_t>(y) * static_cast<size_t>(width) + static_cast<size_t>(x)) * kAovChannels;
  }
  const float* pixel(int x, int y) const {
    return values.data() +
           (static_cast<size_t>(y) * static_cast<size_t>(width) + static_cast<size_t>(x)) * kAovChannels;
  }
};

}  // namespace fx
