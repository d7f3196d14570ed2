// SPDX-License-Identifier: MIT
// The timeline in the viewer: the panel's window, playback (the animated params set as uniforms
// each time the time changes: no recompile), and keying the live camera.
#include "viewer/viewer.h"

#include "model/keyframe_edits.h"

namespace fx::viewer {

// Above the node canvas, left of the inspector; the time moves on here every frame while playing,
// shown or not.
void Viewer::draw_timeline_panel(ImGuiCond layout, float status_h, float inspector_w, float nodes_h) {
  const Animation timing = editor::timing_of(doc_->graph());
  bool changed = timeline_.advance(last_frame_seconds_, timing);
  if (timeline_.playing()) ++frames_played_;
  const bool popup_open = ImGui::IsPopupOpen(nullptr, ImGuiPopupFlags_AnyPopupId | ImGuiPopupFlags_AnyPopupLevel);
  // Space over the canvas opens its add menu; over the picture and the other panels it plays and
  // pauses (viewer_input.cpp routes keys by hover).
  const bool keys = !keys_for(editor::KeyTarget::Canvas) && !keys_for(editor::KeyTarget::TextField) &&
                    !keys_for(editor::KeyTarget::Popup);
  changed |= timeline_.shortcuts(timing, keys && !popup_open && !ImGui::IsAnyItemActive());
  if (show_timeline_) {
    const ImVec2 display = ImGui::GetIO().DisplaySize;
    const ImGuiStyle& style = ImGui::GetStyle();
    // Title, transport row, bar, hint line.
    const float h = ImGui::GetFrameHeight() * 3.7f + ImGui::GetTextLineHeight() + style.ItemSpacing.y * 2 +
                    style.WindowPadding.y * 2;
    ImGui::SetNextWindowPos({0, display.y - status_h - (show_nodes_ ? nodes_h : 0.0f) - h}, layout);
    ImGui::SetNextWindowSize({display.x - (show_inspector_ ? inspector_w : 0.0f), h}, layout);
    ImGui::SetNextWindowBgAlpha(0.85f);
    if (ImGui::Begin("Timeline", &show_timeline_, ImGuiWindowFlags_NoScrollbar)) {
      record_panel();
      TimelineResult r = timeline_.draw(*doc_, changed);
      if (!r.message.empty()) set_status(r.message, true);
      apply(r.commands, r.merge, "");
      if (r.seal) doc_->seal();
      if (r.key_camera) key_camera();
    }
    ImGui::End();
  }
  if (changed) push_animation();
}

void Viewer::push_animation() {
  if (!has_shader_) return;
  push_animated_uniforms();
  restart_ = true;  // while playing, each frame starts the progressive schedule again
}

// The animated params at the timeline's time into the current program (also after the baked
// program swaps in: its uniforms start at the graph's static values).
void Viewer::push_animated_uniforms() {
  const double t = timeline_.time();
  if (!animated_ || animated_revision_ != doc_->revision() || animated_shader_hash_ != shader_.hash) {
    animated_ = std::make_unique<cli::AnimatedUniforms>(doc_->graph(), shader_);
    animated_revision_ = doc_->revision();
    animated_shader_hash_ = shader_.hash;
  }
  const std::string& out = doc_->graph().output;
  const ParamSlot* position = shader_.find_param(out, "camera_position");
  const ParamSlot* target = shader_.find_param(out, "camera_target");
  animated_->for_each(t, [&](const std::string& uniform, const std::vector<double>& v) {
    if ((position && uniform == position->uniform) || (target && uniform == target->uniform)) return;  // via camera_
    renderer_->set_param(uniform, v);
    probe_->set_param(uniform, v);
  });
  // An animated camera is the view at this time (a camera gesture in progress keeps the hand's view).
  if (auto c = editor::camera_at(doc_->graph(), library_, t);
      c && !camera_gesture_ && (c->position != camera_.position() || c->target != camera_.target())) {
    camera_.set(c->position, c->target, c->up);
    push_camera();
  }
}

void Viewer::key_camera() {
  commit_camera();  // first, so the key is built on the graph the gesture left
  apply({editor::key_camera(doc_->graph(), library_, timeline_.time(), {camera_.position(), camera_.target()})}, false,
        "");
  doc_->seal();
}

}  // namespace fx::viewer
