// SPDX-License-Identifier: MIT
#include "fx/render_passes.h"

#include <array>
#include <stdexcept>

namespace fx {
namespace {

constexpr std::array<std::string_view, 4> kBeautyChannels{"R", "G", "B", "A"};
constexpr std::array<std::string_view, 1> kZChannels{"Z"};
constexpr std::array<std::string_view, 3> kNormalChannels{"N.X", "N.Y", "N.Z"};
constexpr std::array<std::string_view, 3> kAlbedoChannels{"albedo.R", "albedo.G", "albedo.B"};
constexpr std::array<std::string_view, 3> kPositionChannels{"P.X", "P.Y", "P.Z"};
constexpr std::array<std::string_view, 1> kStepsChannels{"steps.Y"};
constexpr std::array<std::string_view, 1> kAlphaChannels{"A"};

const std::array<RenderPassInfo, 7> kPasses{{
    {RenderPass::Beauty, "beauty", kBeautyChannels, "the scene-linear mean colour (A: 1, or the coverage with alpha)"},
    {RenderPass::Z, "z", kZChannels, "depth along the view axis of the samples that hit; 1e10 where none did"},
    {RenderPass::Normal, "n", kNormalChannels, "world-space normal"},
    {RenderPass::Albedo, "albedo", kAlbedoChannels, "the colour input at the first hit"},
    {RenderPass::Position, "p", kPositionChannels, "world-space position of the first hit"},
    {RenderPass::Steps, "steps", kStepsChannels, "camera-ray march steps"},
    {RenderPass::Alpha, "alpha", kAlphaChannels, "hit coverage over the samples (the beauty's A)"},
}};

}  // namespace

std::span<const RenderPassInfo> render_passes() { return kPasses; }

std::string render_pass_names() {
  std::string out;
  for (const RenderPassInfo& p : kPasses) out += (out.empty() ? "" : ", ") + std::string(p.name);
  return out;
}

PassSet parse_passes(std::string_view list) {
  PassSet set = 0;
  size_t start = 0;
  while (true) {
    const size_t comma = list.find(',', start);
    const std::string_view word = list.substr(start, comma == std::string_view::npos ? list.npos : comma - start);
    bool known = false;
    for (const RenderPassInfo& p : kPasses) {
      if (p.name != word) continue;
      set |= pass_bit(p.pass);
      known = true;
    }
    if (!known) {
      throw std::invalid_argument("--passes " + std::string(list) + ": unknown pass '" + std::string(word) +
                                  "' (valid: " + render_pass_names() + ")");
    }
    if (comma == std::string_view::npos) return set;
    start = comma + 1;
  }
}

}  // namespace fx
