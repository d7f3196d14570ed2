// SPDX-License-Identifier: MIT
// The timeline panel: transport, timing fields and the scrub bar with the selected node's keys.
#include "viewer/timeline_panel.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "model/keyframe_edits.h"

namespace fx::viewer {

namespace {

double snap_to_frame(double seconds, const Animation& a) { return std::round(seconds * a.fps) / a.fps; }

// The times of the node's keys, one per column (keys of several tracks within half a frame share it).
std::vector<double> key_columns(const Graph& g, const std::string& node) {
  std::vector<double> times;
  if (!g.animation) return times;
  const double half_frame = 0.5 / g.animation->fps;
  for (const AnimationTrack& t : g.animation->tracks)
    if (t.node == node)
      for (const AnimationKey& k : t.keys)
        if (std::none_of(times.begin(), times.end(), [&](double x) { return std::abs(x - k.time) < half_frame; }))
          times.push_back(k.time);
  std::sort(times.begin(), times.end());
  return times;
}

void diamond(ImDrawList* dl, ImVec2 c, float r, ImU32 fill, ImU32 edge) {
  const ImVec2 a{c.x, c.y - r}, b{c.x + r, c.y}, d{c.x, c.y + r}, e{c.x - r, c.y};
  dl->AddQuadFilled(a, b, d, e, fill);
  dl->AddQuad(a, b, d, e, edge, 1.5f);
}

}  // namespace

void TimelinePanel::set_time(double seconds, const Animation& timing) {
  time_ = std::clamp(std::isfinite(seconds) ? seconds : 0.0, 0.0, timing.duration);
}

void TimelinePanel::toggle_playing(const Animation& timing) {
  playing_ = !playing_;
  if (playing_ && time_ >= timing.duration - 0.5 / timing.fps) time_ = 0.0;
  if (!playing_) set_time(snap_to_frame(time_, timing), timing);  // keys land on frames
}

bool TimelinePanel::advance(double dt, const Animation& timing) {
  if (!playing_) return false;
  time_ += std::max(0.0, dt);
  if (time_ >= timing.duration) {
    if (timing.loop) time_ = std::fmod(time_, timing.duration);
    else {
      time_ = timing.duration;
      playing_ = false;
    }
  }
  return true;
}

bool TimelinePanel::shortcuts(const Animation& timing, bool keys_free) {
  if (!keys_free || ImGui::GetIO().WantTextInput || ImGui::GetIO().KeyCtrl) return false;
  const double before = time_;
  const bool was_playing = playing_;
  if (ImGui::IsKeyPressed(GLFW_KEY_SPACE, false)) toggle_playing(timing);
  const bool shift = ImGui::GetIO().KeyShift;
  if (ImGui::IsKeyPressed(GLFW_KEY_LEFT)) {
    playing_ = false;
    set_time(shift ? 0.0 : snap_to_frame(time_, timing) - 1.0 / timing.fps, timing);
  }
  if (ImGui::IsKeyPressed(GLFW_KEY_RIGHT)) {
    playing_ = false;
    set_time(shift ? timing.duration : snap_to_frame(time_, timing) + 1.0 / timing.fps, timing);
  }
  return time_ != before || playing_ != was_playing;
}

TimelineResult TimelinePanel::draw(const editor::EditorDocument& doc, bool& time_changed) {
  TimelineResult result;
  const Graph& g = doc.graph();
  const Animation timing = editor::timing_of(g);
  if (time_ > timing.duration) set_time(timing.duration, timing);

  // Transport and timing.
  if (ImGui::Button(playing_ ? "Pause" : "Play", {ImGui::GetFrameHeight() * 2.6f, 0})) {
    toggle_playing(timing);
    time_changed = true;
  }
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Space: play/pause; Left/Right: a frame; Shift+Left/Right: start/end");
  ImGui::SameLine();
  bool loop = timing.loop;
  if (ImGui::Checkbox("Loop", &loop))
    result.commands.push_back(editor::set_timing(g, timing.duration, timing.fps, loop));
  ImGui::SameLine();
  const long long frame = std::llround(time_ * timing.fps);
  ImGui::Text("frame %4lld / %d  %6.2f s", frame, timing.frame_count(), time_);
  ImGui::SameLine();
  float duration = static_cast<float>(timing.duration), fps = static_cast<float>(timing.fps);
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * 4.5f);
  if (ImGui::DragFloat("s##duration", &duration, 0.05f, 0.1f, 3600.0f, "%.2f")) {
    result.commands.push_back(editor::set_timing(g, duration, timing.fps, timing.loop));
    result.merge = true;
  }
  if (ImGui::IsItemDeactivatedAfterEdit()) result.seal = true;
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("duration in seconds");
  ImGui::SameLine();
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * 3.5f);
  if (ImGui::DragFloat("fps", &fps, 0.2f, 1.0f, 240.0f, "%.0f")) {
    result.commands.push_back(editor::set_timing(g, timing.duration, std::round(fps), timing.loop));
    result.merge = true;
  }
  if (ImGui::IsItemDeactivatedAfterEdit()) result.seal = true;
  ImGui::SameLine();
  if (ImGui::Button("Key camera")) result.key_camera = true;
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("key camera_position, camera_target and fov at the current time");

  // The scrub bar: seconds ticks, the selected node's key columns, the playhead.
  const std::string node = doc.selection.size() == 1 ? *doc.selection.begin() : "";
  if (selected_ && (selected_->node != node || editor::keys_at(g, node, selected_->time).empty())) selected_.reset();
  const ImVec2 p0 = ImGui::GetCursorScreenPos();
  const float width = std::max(50.0f, ImGui::GetContentRegionAvail().x), height = ImGui::GetFrameHeight() * 1.7f;
  const float pad = 8.0f;  // the ends' keys stay whole inside the bar
  ImGui::InvisibleButton("##scrub", {width, height});
  const bool hovered = ImGui::IsItemHovered(), active = ImGui::IsItemActive();
  auto x_of = [&](double t) { return p0.x + pad + static_cast<float>(t / timing.duration) * (width - 2 * pad); };
  auto t_of = [&](float x) {
    return snap_to_frame(std::clamp((x - p0.x - pad) / (width - 2 * pad), 0.0f, 1.0f) * timing.duration, timing);
  };
  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->AddRectFilled(p0, {p0.x + width, p0.y + height}, IM_COL32(30, 30, 34, 255), 3.0f);
  const double tick = timing.duration > 30 ? 10.0 : timing.duration > 8 ? 2.0 : 1.0;
  for (double t = 0.0; t <= timing.duration + 1e-9; t += tick) {
    dl->AddLine({x_of(t), p0.y + 2}, {x_of(t), p0.y + height}, IM_COL32(70, 70, 80, 255));
    char label[16];
    std::snprintf(label, sizeof label, "%gs", t);
    const float w = ImGui::CalcTextSize(label).x;  // the last one inside the bar, left of its tick
    const float lx = x_of(t) + 3 + w > p0.x + width ? x_of(t) - 3 - w : x_of(t) + 3;
    dl->AddText({lx, p0.y + 1}, IM_COL32(130, 130, 140, 255), label);
  }
  const std::vector<double> columns = key_columns(g, node);
  const ImVec2 mouse = ImGui::GetIO().MousePos;
  const float r = height * 0.2f, cy = p0.y + height * 0.7f;  // below the seconds labels
  std::optional<double> under_mouse;
  for (double t : columns)
    if (hovered && std::abs(mouse.x - x_of(t)) <= r + 2 && std::abs(mouse.y - cy) <= r + 4) under_mouse = t;
  for (double t : columns) {
    const bool sel = selected_ && std::abs(selected_->time - t) < 0.5 / timing.fps;
    diamond(dl, {x_of(t), cy}, r, sel ? IM_COL32(255, 200, 60, 255) : IM_COL32(200, 170, 80, 255),
            sel || under_mouse == t ? IM_COL32(255, 255, 255, 255) : IM_COL32(20, 20, 20, 255));
  }
  const float px = x_of(time_);
  dl->AddLine({px, p0.y}, {px, p0.y + height}, IM_COL32(230, 70, 70, 255), 2.0f);

  if (ImGui::IsItemClicked(ImGuiMouseButton_Left)) {
    press_x_ = mouse.x;
    if (under_mouse) {
      selected_ = Column{node, *under_mouse};
      dragging_key_ = true;
    } else {
      selected_.reset();
      scrubbing_ = true;
      playing_ = false;
    }
  }
  if (!active) {
    if (dragging_key_ || scrubbing_) result.seal = true;
    dragging_key_ = scrubbing_ = false;
  }
  if (active && scrubbing_) {
    const double t = t_of(mouse.x);
    if (t != time_) {
      time_ = t;
      time_changed = true;
    }
  }
  // A key moves once the mouse has travelled a few pixels, so a quick click only selects it.
  if (active && dragging_key_ && selected_ && std::abs(mouse.x - press_x_) > 3.0f) {
    const double t = t_of(mouse.x);
    if (std::abs(t - selected_->time) >= 0.5 / timing.fps) {
      try {
        result.commands.push_back(editor::move_keys(g, editor::keys_at(g, node, selected_->time), t));
        result.merge = true;
        selected_->time = t;
      } catch (const std::invalid_argument& e) {
        result.message = e.what();  // onto another key: it stays
      }
    }
  }
  if (hovered && under_mouse && !active) {
    std::string names;
    for (const auto& k : editor::keys_at(g, node, *under_mouse)) names += (names.empty() ? "" : ", ") + k.param;
    ImGui::SetTooltip("%s at %.3g s: %s\n(drag to move, Delete removes)", node.c_str(), *under_mouse, names.c_str());
  }
  if (selected_ && ImGui::IsWindowFocused() && !ImGui::GetIO().WantTextInput &&
      (ImGui::IsKeyPressed(GLFW_KEY_DELETE, false) || ImGui::IsKeyPressed(GLFW_KEY_BACKSPACE, false))) {
    result.commands.push_back(editor::delete_keys(g, editor::keys_at(g, node, selected_->time)));
    selected_.reset();
  }
  if (node.empty()) ImGui::TextDisabled("Select a node to see its keys; the diamond beside a param keys it.");
  else if (columns.empty())
    ImGui::TextDisabled("%s has no keys: the diamond beside a param keys it at the current time.", node.c_str());
  else
    ImGui::TextDisabled("%s: %d key time(s); click one to select, drag to move, Delete removes.", node.c_str(),
                        static_cast<int>(columns.size()));
  return result;
}

}  // namespace fx::viewer
