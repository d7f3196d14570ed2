// SPDX-License-Identifier: MIT
#pragma once
// The panels drawn over the fractal, rasterised only when they change. ImGui still runs every
// frame (input, widgets, tessellation), so no click or key is ever skipped; what is skipped is
// llvmpipe filling the panels' pixels again when the frame's draw data is the same as the last
// one (same vertices, indices, commands, textures and window size). The panels then come from a
// window-sized layer, composited over the picture as a few textured quads. When only some windows
// changed (the status line's fps, an F12 progress bar, a hover), only their part of the layer is
// drawn again. A still frame (picture + panels) is kept whole and only copied to the window while
// neither changes.
#include <epoxy/gl.h>
#include <imgui.h>

#include <cstdint>
#include <functional>
#include <vector>

namespace fx::viewer {

class UiLayer {
 public:
  UiLayer() = default;  // GL objects are made on the first draw, with the context current
  ~UiLayer();
  UiLayer(const UiLayer&) = delete;
  UiLayer& operator=(const UiLayer&) = delete;

  // Draws the frame into framebuffer 0: the picture (`draw_picture(framebuffer)` draws it into
  // the framebuffer it is given), then the panels over it. `cache_frame` (a still picture): the
  // composed frame is kept and only copied while neither `picture_serial` nor the panels change.
  // `enabled` false: the picture and ImGui's backend every frame, nothing kept.
  void present(ImDrawData* data, bool enabled, bool cache_frame, std::uint64_t picture_serial,
               const std::function<void(GLuint)>& draw_picture);

  long long redraws() const { return redraws_; }                  // frames whose panels were rasterised
  long long partial_redraws() const { return partial_redraws_; }  // ...of which only a changed part
  long long reuses() const { return reuses_; }                    // frames that composited the layer as it was
  long long frames_composed() const { return frames_composed_; }  // still frames composed (the others: a copy)

  // A hash of everything in one draw list that decides its pixels.
  static std::uint64_t fingerprint(const ImDrawList& list);
  // The screen rects (x0, y0, x1, y1) of the draw lists, merged until none overlap, so the
  // composite blends each pixel once.
  static std::vector<ImVec4> covered_rects(const ImDrawData& data);

 private:
  struct ListPrint {
    const void* owner = nullptr;  // the ImGui window's name (a stable pointer while it lives)
    std::uint64_t hash = 0;
    ImVec4 rect;  // what its commands may cover
  };
  void resize(int width, int height);
  void release();
  void rasterise(ImDrawData* data, const ImVec4* dirty);
  bool update(ImDrawData* data);
  void composite(ImDrawData* data);

  GLuint texture_ = 0, framebuffer_ = 0;
  int width_ = 0, height_ = 0;
  bool valid_ = false;
  ImVec2 display_{0, 0};
  std::vector<ListPrint> prints_;
  std::vector<ImVec4> rects_;
  long long redraws_ = 0, partial_redraws_ = 0, reuses_ = 0, frames_composed_ = 0;
  // The last composed still frame.
  GLuint frame_texture_ = 0, frame_framebuffer_ = 0;
  bool frame_valid_ = false;
  std::uint64_t frame_serial_ = 0;
};

}  // namespace fx::viewer
