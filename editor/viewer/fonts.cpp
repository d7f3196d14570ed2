// SPDX-License-Identifier: MIT
// Font discovery and the size ladder of the canvas fonts.
#include "viewer/fonts.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>

namespace fx::viewer {

namespace {
// From fonts-dejavu-core (scripts/install-deps.sh); the others are where other distributions keep it.
constexpr const char* kCandidates[] = {
    "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
    "/usr/share/fonts/TTF/DejaVuSans.ttf",
    "/usr/share/fonts/dejavu/DejaVuSans.ttf",
    "/usr/share/fonts/dejavu-sans-fonts/DejaVuSans.ttf",
};
// Canvas text sizes in pixels: about 12% apart, so the nearest is never more than 6% off.
constexpr float kCanvasSizes[] = {7, 8, 9, 10, 11, 12, 13.5f, 15, 17, 19, 21.5f, 24, 27, 30, 34};
}  // namespace

std::string find_ui_font() {
  std::error_code ec;
  if (const char* env = std::getenv("FXPLORER_FONT"); env && *env && std::filesystem::is_regular_file(env, ec))
    return env;
  for (const char* path : kCandidates)
    if (std::filesystem::is_regular_file(path, ec)) return path;
  return {};
}

void CanvasFonts::load(float ui_size) {
  ImFontAtlas* atlas = ImGui::GetIO().Fonts;
  sizes_.clear();
  const std::string path = find_ui_font();
  if (path.empty()) {
    atlas->AddFontDefault();
    message_ =
        "no DejaVuSans.ttf found (install fonts-dejavu-core or set FXPLORER_FONT): using the built-in bitmap font";
    return;
  }
  ImFontConfig config;
  config.OversampleH = 2;                                                  // sharper small text at fractional positions
  ImFont* ui = atlas->AddFontFromFileTTF(path.c_str(), ui_size, &config);  // the first font is ImGui's default
  if (!ui) {
    atlas->AddFontDefault();
    message_ = path + ": cannot be read as a TrueType font: using the built-in bitmap font";
    return;
  }
  for (float size : kCanvasSizes) {
    ImFont* f = size == ui_size ? ui : atlas->AddFontFromFileTTF(path.c_str(), size, &config);
    if (f) sizes_.emplace_back(size, f);
  }
  std::filesystem::path mono = std::filesystem::path(path).replace_filename("DejaVuSansMono.ttf");
  std::error_code ec;
  if (std::filesystem::is_regular_file(mono, ec)) mono_ = atlas->AddFontFromFileTTF(mono.c_str(), ui_size, &config);
  if (!mono_) mono_ = atlas->AddFontDefault();
  message_.clear();
}

std::pair<ImFont*, float> CanvasFonts::nearest(float pixels) const {
  if (sizes_.empty()) return {ImGui::GetFont(), std::max(6.0f, pixels)};
  const auto* best = &sizes_.front();
  for (const auto& s : sizes_)
    if (std::abs(std::log(s.first / pixels)) < std::abs(std::log(best->first / pixels))) best = &s;
  return {best->second, best->first};
}

}  // namespace fx::viewer
