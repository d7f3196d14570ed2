// SPDX-License-Identifier: MIT
#include "viewer/node_previews.h"

#include <algorithm>
#include <vector>

#include "fx/codegen.h"
#include "model/node_preview.h"

namespace fx::viewer {

NodePreviews::NodePreviews() : renderer_(std::make_unique<Renderer>()) {}

NodePreviews::~NodePreviews() {
  job_.reset();
  for (const auto& [key, texture] : textures_) glDeleteTextures(1, &texture);
}

GLuint NodePreviews::texture(const std::string& node_id) const {
  auto key = node_keys_.find(node_id);
  if (key == node_keys_.end()) return 0;
  auto it = textures_.find(key->second);
  return it == textures_.end() ? 0 : it->second;
}

void NodePreviews::library_changed() {
  job_.reset();
  for (const auto& [key, texture] : textures_) glDeleteTextures(1, &texture);
  textures_.clear();
  failed_.clear();
  keyed_ = false;
}

void NodePreviews::update(const Graph& graph, const NodeLibrary& library, long revision, bool idle) {
  // Keys are found again only when the document changed: the canvas asks every frame.
  if (!keyed_ || revision != last_revision_) {
    keyed_ = true;
    last_revision_ = revision;
    node_keys_.clear();
    pending_.clear();
    for (const Node& n : graph.nodes) {
      auto preview = editor::build_node_preview(graph, library, n.id);
      if (!preview) continue;
      node_keys_[n.id] = preview->hash;
      const bool queued =
          std::any_of(pending_.begin(), pending_.end(), [&](const auto& p) { return p.first == preview->hash; });
      if (!textures_.count(preview->hash) && !failed_.count(preview->hash) && !queued)
        pending_.emplace_back(preview->hash, std::move(preview->graph));
    }
    // Thumbnails of graphs long gone are dropped once the cache is well over the document's size.
    if (textures_.size() > 2 * node_keys_.size() + 32) {
      std::set<std::uint64_t> used;
      for (const auto& [id, key] : node_keys_) used.insert(key);
      for (auto it = textures_.begin(); it != textures_.end();)
        if (used.count(it->first)) ++it;
        else glDeleteTextures(1, &it->second), it = textures_.erase(it);
    }
  }
  if (!idle || (!job_ && pending_.empty())) return;

  GLint framebuffer = 0, viewport[4] = {0, 0, 0, 0};
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &framebuffer);
  glGetIntegerv(GL_VIEWPORT, viewport);
  try {
    if (!job_) start_next(library);
    if (job_ && job_->step(kStepBudget)) finish();
  } catch (const std::exception&) {
    // A preview that fails (a shader the driver refuses, a lost draw) leaves its node bare; the
    // main view reports the graph's own problems.
    failed_.insert(job_key_);
    drop_pending(job_key_);
    job_.reset();
  }
  glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(framebuffer));
  glViewport(viewport[0], viewport[1], viewport[2], viewport[3]);
}

void NodePreviews::drop_pending(std::uint64_t key) {
  pending_.erase(std::remove_if(pending_.begin(), pending_.end(), [&](const auto& p) { return p.first == key; }),
                 pending_.end());
}

void NodePreviews::start_next(const NodeLibrary& library) {
  auto next = pending_.begin();
  job_key_ = next->first;
  renderer_->set_shader(generate_shader(next->second, library));
  RenderSettings settings;
  settings.width = kWidth;
  settings.height = kHeight;
  settings.samples = 4;
  settings.tile_size = 32;
  settings.draw_budget = kStepBudget;  // pieces shrink until one fits the step
  // The resolve's own program: the scene's would compile again on the UI thread (RenderSettings::display).
  settings.display = generate_shader(next->second, library, {Target::Display, false});
  job_ = std::make_unique<RenderJob>(*renderer_, settings);
}

void NodePreviews::finish() {
  Image image = job_->take_image();
  for (size_t i = 3; i < image.rgba.size(); i += 4) image.rgba[i] = 1.0f;  // opaque on the canvas
  job_.reset();
  drop_pending(job_key_);
  GLuint texture = 0;
  glGenTextures(1, &texture);
  glBindTexture(GL_TEXTURE_2D, texture);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  // Row 0 is the top, as ImGui's (0, 0) texture corner is.
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, image.width, image.height, 0, GL_RGBA, GL_FLOAT, image.rgba.data());
  glBindTexture(GL_TEXTURE_2D, 0);
  textures_[job_key_] = texture;
}

}  // namespace fx::viewer
