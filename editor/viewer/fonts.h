// SPDX-License-Identifier: MIT
#pragma once
// TrueType text for the UI and the node canvas: DejaVu Sans (Debian's fonts-dejavu-core)
// rasterised at several pixel sizes, so canvas labels are drawn at the size nearest the zoom
// instead of a 13 px bitmap font scaled (blurry when zoomed in, unreadable when zoomed out).
#include <imgui.h>

#include <string>
#include <utility>
#include <vector>

namespace fx::viewer {

class CanvasFonts {
 public:
  // Adds the fonts to the current ImGui context's atlas (before the backend builds it). Falls back
  // to ImGui's built-in bitmap font, with a message saying so, when no .ttf is found.
  // $FXPLORER_FONT names another .ttf.
  void load(float ui_size);
  // The font and the pixel size to draw `pixels`-high text with: the nearest rasterised size (drawn
  // at its own size, so no resampling blur); the UI font when only the fallback exists.
  std::pair<ImFont*, float> nearest(float pixels) const;
  const std::string& message() const { return message_; }
  // A monospace font for code (the code node's editor): DejaVu Sans Mono beside the UI font, else
  // ImGui's built-in bitmap font (monospace too).
  ImFont* mono() const { return mono_; }
  bool truetype() const { return !sizes_.empty(); }

 private:
  std::vector<std::pair<float, ImFont*>> sizes_;
  ImFont* mono_ = nullptr;
  std::string message_;
};

// The .ttf the viewer uses ("" when none is installed).
std::string find_ui_font();

}  // namespace fx::viewer
