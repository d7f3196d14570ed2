// SPDX-License-Identifier: MIT
#pragma once
// Several float targets drawn at once (multiple render targets): the tile's accumulation with
// the squares of its samples beside it (adaptive sampling's variance, RenderSettings::noise) and
// the AOV passes (RenderSettings::aovs). Each layer is a RenderTarget of its own, so it reads
// back and clears like one; the set's framebuffer has every layer attached, draw buffer i to
// layer i, so one draw adds a fragment's outputs 0..count-1 into them.
#include <epoxy/gl.h>

#include <array>

#include "gl/render_target.h"

namespace fx::gl {

class TargetSet {
 public:
  static constexpr int kMaxLayers = 4;

  TargetSet() = default;
  ~TargetSet();
  TargetSet(const TargetSet&) = delete;
  TargetSet& operator=(const TargetSet&) = delete;

  // `count` RGBA32F layers of width x height; reallocates only when one of them changes.
  void ensure(int width, int height, int count);
  void release();
  void abandon();      // forgets the GL names: their context is gone
  void clear() const;  // every layer to 0

  GLuint framebuffer() const { return framebuffer_; }
  const RenderTarget& layer(int i) const { return layers_[static_cast<size_t>(i)]; }
  int count() const { return count_; }
  bool allocated() const { return framebuffer_ != 0; }

 private:
  std::array<RenderTarget, kMaxLayers> layers_;
  int count_ = 0;
  GLuint framebuffer_ = 0;
};

}  // namespace fx::gl
