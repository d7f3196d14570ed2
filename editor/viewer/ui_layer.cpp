// SPDX-License-Identifier: MIT
#include "viewer/ui_layer.h"

#include <backends/imgui_impl_opengl3.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <optional>

#include "viewer/color_target.h"

namespace fx::viewer {

namespace {

// 64-bit FNV-1a over whole words (a frame's draw data is a few MB at most: well under a millisecond).
struct Hasher {
  std::uint64_t h = 1469598103934665603ull;
  void bytes(const void* data, size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    size_t i = 0;
    for (; i + 8 <= n; i += 8) {
      std::uint64_t w;
      std::memcpy(&w, p + i, 8);
      h = (h ^ w) * 1099511628211ull;
    }
    for (; i < n; ++i) h = (h ^ p[i]) * 1099511628211ull;
  }
  template <class T>
  void value(const T& v) {
    bytes(&v, sizeof v);
  }
};

// Premultiplied alpha over the picture: the layer was drawn with ImGui's blending into a clear
// target, so its colour is already multiplied by its alpha.
void premultiplied_blend(const ImDrawList*, const ImDrawCmd*) {
  glBlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
}

bool overlap(const ImVec4& a, const ImVec4& b) { return a.x < b.z && b.x < a.z && a.y < b.w && b.y < a.w; }
ImVec4 unite(const ImVec4& a, const ImVec4& b) {
  return {std::min(a.x, b.x), std::min(a.y, b.y), std::max(a.z, b.z), std::max(a.w, b.w)};
}
ImVec4 intersect(const ImVec4& a, const ImVec4& b) {
  return {std::max(a.x, b.x), std::max(a.y, b.y), std::min(a.z, b.z), std::min(a.w, b.w)};
}
bool empty(const ImVec4& r) { return r.x >= r.z || r.y >= r.w; }

// The whole pixels a draw list may cover, inside the display; empty when none. Its vertices bound
// it (a window's first commands clip to the whole screen, not to the window).
ImVec4 list_rect(const ImDrawList& list, const ImVec4& display) {
  ImVec4 clip{display.z, display.w, display.x, display.y};
  for (const ImDrawCmd& cmd : list.CmdBuffer)
    if (cmd.ElemCount != 0 && !cmd.UserCallback) clip = unite(clip, cmd.ClipRect);
  ImVec4 r{display.z, display.w, display.x, display.y};
  for (const ImDrawVert& v : list.VtxBuffer)
    r = {std::min(r.x, v.pos.x), std::min(r.y, v.pos.y), std::max(r.z, v.pos.x), std::max(r.w, v.pos.y)};
  r = intersect(r, clip);
  return intersect({std::floor(r.x), std::floor(r.y), std::ceil(r.z), std::ceil(r.w)}, display);
}

ImVec4 display_rect(const ImDrawData& data) {
  return {data.DisplayPos.x, data.DisplayPos.y, data.DisplayPos.x + data.DisplaySize.x,
          data.DisplayPos.y + data.DisplaySize.y};
}

}  // namespace

UiLayer::~UiLayer() { release(); }

void UiLayer::release() {
  for (GLuint* fb : {&framebuffer_, &frame_framebuffer_})
    if (*fb != 0) glDeleteFramebuffers(1, fb);
  for (GLuint* t : {&texture_, &frame_texture_})
    if (*t != 0) glDeleteTextures(1, t);
  framebuffer_ = texture_ = frame_framebuffer_ = frame_texture_ = 0;
  frame_valid_ = false;
  width_ = height_ = 0;
  valid_ = false;
}

void UiLayer::resize(int width, int height) {
  if (width == width_ && height == height_) return;
  release();
  create_color_target(width, height, texture_, framebuffer_);
  // Texel for pixel: the composite's quads sit exactly on the layer's pixels.
  glTextureParameteri(texture_, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTextureParameteri(texture_, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  create_color_target(width, height, frame_texture_, frame_framebuffer_);
  width_ = width;
  height_ = height;
}

std::uint64_t UiLayer::fingerprint(const ImDrawList& list) {
  Hasher h;
  h.bytes(list.VtxBuffer.Data, static_cast<size_t>(list.VtxBuffer.Size) * sizeof(ImDrawVert));
  h.bytes(list.IdxBuffer.Data, static_cast<size_t>(list.IdxBuffer.Size) * sizeof(ImDrawIdx));
  for (const ImDrawCmd& cmd : list.CmdBuffer) {
    h.value(cmd.ClipRect);
    h.value(cmd.TextureId);
    h.value(cmd.VtxOffset);
    h.value(cmd.IdxOffset);
    h.value(cmd.ElemCount);
    h.value(cmd.UserCallback);
    h.value(cmd.UserCallbackData);
  }
  return h.h;
}

std::vector<ImVec4> UiLayer::covered_rects(const ImDrawData& data) {
  const ImVec4 display = display_rect(data);
  std::vector<ImVec4> rects;
  for (int i = 0; i < data.CmdListsCount; ++i)
    if (ImVec4 r = list_rect(*data.CmdLists[i], display); !empty(r)) rects.push_back(r);
  // Overlapping rects become their bounding box until none overlap (a tooltip over a panel).
  for (bool merged = true; merged;) {
    merged = false;
    for (size_t a = 0; a < rects.size() && !merged; ++a)
      for (size_t b = a + 1; b < rects.size() && !merged; ++b)
        if (overlap(rects[a], rects[b])) {
          rects[a] = unite(rects[a], rects[b]);
          rects.erase(rects.begin() + static_cast<std::ptrdiff_t>(b));
          merged = true;
        }
  }
  return rects;
}

// Draws `data` into the layer: all of it, or only what falls in `dirty` (the rest of the layer
// stays as it was).
void UiLayer::rasterise(ImDrawData* data, const ImVec4* dirty) {
  GLint previous = 0;
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &previous);
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
  const float clear[4] = {0, 0, 0, 0};
  if (!dirty) {
    glClearBufferfv(GL_COLOR, 0, clear);
    ImGui_ImplOpenGL3_RenderDrawData(data);
  } else {
    // The backend sets its own scissor per command, so the copies' clip rects carry the limit.
    const float sx = data->FramebufferScale.x, sy = data->FramebufferScale.y;
    const ImVec2 o = data->DisplayPos;
    glEnable(GL_SCISSOR_TEST);
    glScissor(static_cast<GLint>((dirty->x - o.x) * sx), static_cast<GLint>(height_ - (dirty->w - o.y) * sy),
              static_cast<GLsizei>((dirty->z - dirty->x) * sx), static_cast<GLsizei>((dirty->w - dirty->y) * sy));
    glClearBufferfv(GL_COLOR, 0, clear);
    glDisable(GL_SCISSOR_TEST);
    std::vector<ImDrawList*> copies;
    for (int i = 0; i < data->CmdListsCount; ++i) {
      ImDrawList* copy = data->CmdLists[i]->CloneOutput();
      for (ImDrawCmd& cmd : copy->CmdBuffer)
        if (!cmd.UserCallback) {
          cmd.ClipRect = intersect(cmd.ClipRect, *dirty);
          if (empty(cmd.ClipRect)) cmd.ClipRect = {0, 0, 0, 0};  // the backend skips it
        }
      copies.push_back(copy);
    }
    ImDrawData part = *data;
    part.CmdLists = copies.data();
    ImGui_ImplOpenGL3_RenderDrawData(&part);
    for (ImDrawList* copy : copies) IM_DELETE(copy);
  }
  glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(previous));
}

void UiLayer::present(ImDrawData* data, bool enabled, bool cache_frame, std::uint64_t picture_serial,
                      const std::function<void(GLuint)>& draw_picture) {
  const int fw = static_cast<int>(data->DisplaySize.x * data->FramebufferScale.x);
  const int fh = static_cast<int>(data->DisplaySize.y * data->FramebufferScale.y);
  if (!enabled || fw <= 0 || fh <= 0) {
    if (texture_ != 0) release();
    draw_picture(0);
    ImGui_ImplOpenGL3_RenderDrawData(data);
    return;
  }
  resize(fw, fh);
  const bool ui_changed = update(data);
  if (!cache_frame) {
    frame_valid_ = false;
    draw_picture(0);
    composite(data);
    return;
  }
  if (!frame_valid_ || ui_changed || picture_serial != frame_serial_) {
    draw_picture(frame_framebuffer_);
    composite(data);
    frame_valid_ = true;
    frame_serial_ = picture_serial;
    ++frames_composed_;
  }
  glBlitNamedFramebuffer(frame_framebuffer_, 0, 0, 0, fw, fh, 0, 0, fw, fh, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

// Rasterises what changed into the layer; returns whether anything did.
bool UiLayer::update(ImDrawData* data) {
  const ImVec4 display = display_rect(*data);
  std::vector<ListPrint> prints;
  for (int i = 0; i < data->CmdListsCount; ++i)
    prints.push_back(
        {data->CmdLists[i]->_OwnerName, fingerprint(*data->CmdLists[i]), list_rect(*data->CmdLists[i], display)});
  // The same windows in the same order: only the changed ones' old and new rects are drawn again.
  bool same_windows = valid_ && prints.size() == prints_.size() && display_.x == data->DisplaySize.x &&
                      display_.y == data->DisplaySize.y;
  for (size_t i = 0; same_windows && i < prints.size(); ++i) same_windows = prints[i].owner == prints_[i].owner;
  std::optional<ImVec4> dirty;
  bool changed = !same_windows;
  for (size_t i = 0; same_windows && i < prints.size(); ++i)
    if (prints[i].hash != prints_[i].hash) {
      changed = true;
      const ImVec4 r = unite(prints[i].rect, prints_[i].rect);
      dirty = dirty ? unite(*dirty, r) : r;
    }
  if (changed) {
    // A change over much of the window is drawn whole: the copies would cost more than they save.
    const bool partial =
        dirty && !empty(*dirty) &&
        (dirty->z - dirty->x) * (dirty->w - dirty->y) < 0.5f * data->DisplaySize.x * data->DisplaySize.y;
    rasterise(data, partial ? &*dirty : nullptr);
    rects_ = covered_rects(*data);
    valid_ = true;
    ++redraws_;
    partial_redraws_ += partial;
  } else {
    ++reuses_;
  }
  prints_ = std::move(prints);
  display_ = data->DisplaySize;
  return changed;
}

// The layer over the bound framebuffer.
void UiLayer::composite(ImDrawData* data) {
  // The composite goes through ImGui's own backend: one textured quad per covered rect, with a
  // callback that switches its blending to premultiplied alpha.
  ImDrawList list(ImGui::GetDrawListSharedData());
  list._ResetForNewFrame();
  list.PushClipRectFullScreen();
  list.PushTextureID(reinterpret_cast<ImTextureID>(static_cast<intptr_t>(texture_)));
  list.AddCallback(premultiplied_blend, nullptr);
  const float sx = 1.0f / data->DisplaySize.x, sy = 1.0f / data->DisplaySize.y;
  const ImVec2 o = data->DisplayPos;
  for (const ImVec4& r : rects_)
    // The layer's rows run bottom-up (a GL framebuffer), the screen's top-down.
    list.AddImage(list._CmdHeader.TextureId, {r.x, r.y}, {r.z, r.w}, {(r.x - o.x) * sx, 1.0f - (r.y - o.y) * sy},
                  {(r.z - o.x) * sx, 1.0f - (r.w - o.y) * sy});
  list.AddCallback(ImDrawCallback_ResetRenderState, nullptr);
  ImDrawList* lists[] = {&list};
  ImDrawData composite;
  composite.Valid = true;
  composite.CmdLists = lists;
  composite.CmdListsCount = 1;
  composite.TotalVtxCount = list.VtxBuffer.Size;
  composite.TotalIdxCount = list.IdxBuffer.Size;
  composite.DisplayPos = data->DisplayPos;
  composite.DisplaySize = data->DisplaySize;
  composite.FramebufferScale = data->FramebufferScale;
  ImGui_ImplOpenGL3_RenderDrawData(&composite);
}

}  // namespace fx::viewer
