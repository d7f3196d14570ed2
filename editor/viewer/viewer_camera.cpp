// SPDX-License-Identifier: MIT
// The camera on the fractal: mouse and keys outside the panels (orbit, look, zoom, fly), and F,
// which frames the fractal through the distance probe.
#include "viewer/viewer.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "model/vec3_math.h"

namespace fx::viewer {

double Viewer::surface_distance() {
  auto d = probe_->distances({camera_.position()});
  if (d.empty() || !std::isfinite(d[0])) return std::max(1e-3, camera_.distance() * 0.5);
  return std::max(1e-5, static_cast<double>(std::abs(d[0])));
}

editor::Viewport Viewer::visible_viewport() const {
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  std::vector<std::array<double, 4>> panels;
  for (const auto& r : panel_rects_) panels.push_back({r[0], r[1], r[2], r[3]});
  return editor::uncovered_part(display.x, display.y, ImGui::GetFrameHeight(), panels);
}

// F over the fractal: sphere-trace rays from a sphere of directions about the camera target through
// the distance probe to find the surface's extent (editor/model/framing.h), then frame it in the
// part of the window the panels leave visible, keeping the viewing direction.
void Viewer::frame_fractal() {
  const auto t0 = Clock::now();
  int queries = 0;
  editor::DistanceBatch probe = [&](const std::vector<editor::Vec3>& points) {
    ++queries;
    std::vector<float> d = probe_->distances(points);
    return std::vector<double>(d.begin(), d.end());
  };
  editor::ExtentOptions options;
  options.around = camera_.target();
  options.start_radius = std::max(100.0, 4.0 * (camera_.distance() + editor::len(camera_.target())));
  const auto extent = editor::measure_surface(probe, options);
  if (!extent)
    return set_status("F: no surface found within " + std::to_string(int(options.start_radius)) + " of the target",
                      false);
  editor::Viewport view = visible_viewport();
  const Graph& g = doc_->graph();
  if (const Node* render = g.find(g.output))
    if (const NodeDef* def = library_.find(render->type); def && def->find_param("fov")) {
      auto v = value_components(editor::param_value(*render, *def->find_param("fov")));
      if (!v.empty()) view.fov_degrees = v[0];
    }
  const editor::CameraPose pose =
      editor::frame_sphere(extent->centre, extent->radius, editor::sub(camera_.target(), camera_.position()), view);
  camera_.mode = editor::Camera::Mode::Orbit;
  camera_.set(pose.position, pose.target, camera_.up());
  push_camera();
  camera_gesture_ = true;  // one undo step of its own
  last_camera_commit_ = {};
  commit_camera();
  char text[200];
  std::snprintf(text, sizeof text,
                "framed a radius of %.3f about (%.2f, %.2f, %.2f): %d of %d rays hit (%d probe queries, %.0f ms)",
                extent->radius, extent->centre[0], extent->centre[1], extent->centre[2], extent->hits, extent->rays,
                queries, 1000.0 * seconds_since(t0));
  set_status(text, false);
}

// Mouse and keys on the fractal (not over a panel). Returns whether the camera moved.
bool Viewer::camera_input(double dt) {
  ImGuiIO& io = ImGui::GetIO();
  bool moved = false;
  if (!io.WantCaptureMouse) {
    if (ImGui::IsMouseDragging(ImGuiMouseButton_Left, 0.0f) && (io.MouseDelta.x != 0 || io.MouseDelta.y != 0)) {
      if (camera_.mode == editor::Camera::Mode::Orbit) camera_.orbit(io.MouseDelta.x, io.MouseDelta.y);
      else camera_.look(io.MouseDelta.x, io.MouseDelta.y);
      moved = true;
    }
    if (ImGui::IsMouseDragging(ImGuiMouseButton_Right, 0.0f) && (io.MouseDelta.x != 0 || io.MouseDelta.y != 0)) {
      camera_.look(io.MouseDelta.x, io.MouseDelta.y);
      moved = true;
    }
    if (io.MouseWheel != 0.0f) {
      camera_.zoom(io.MouseWheel);
      moved = true;
    }
  }
  // Keys pressed over the picture (viewer_input.cpp), held since: a key that answered a prompt
  // or went to a panel never moves the camera.
  if (!io.WantTextInput && !io.KeyCtrl) {
    editor::FlyKeys keys;
    keys.forward = camera_key(GLFW_KEY_W);
    keys.back = camera_key(GLFW_KEY_S);
    keys.left = camera_key(GLFW_KEY_A);
    keys.right = camera_key(GLFW_KEY_D);
    keys.up = camera_key(GLFW_KEY_E);
    keys.down = camera_key(GLFW_KEY_Q);
    keys.fast = io.KeyShift;
    if (keys.any()) {
      camera_.fly(keys, std::min(dt, 0.1), surface_distance());
      moved = true;
    }
    const bool zoom_in = camera_key(GLFW_KEY_EQUAL) || camera_key(GLFW_KEY_KP_ADD) || camera_key(GLFW_KEY_PAGE_UP);
    const bool zoom_out =
        camera_key(GLFW_KEY_MINUS) || camera_key(GLFW_KEY_KP_SUBTRACT) || camera_key(GLFW_KEY_PAGE_DOWN);
    if (zoom_in || zoom_out) {
      camera_.zoom((zoom_in ? 3.0 : -3.0) * std::min(dt, 0.1));
      moved = true;
    }
    const bool picture = keys_for(editor::KeyTarget::Picture);
    if (picture && ImGui::IsKeyPressed(GLFW_KEY_F, false) && !ImGui::IsAnyItemActive()) frame_fractal();
    if (picture && ImGui::IsKeyPressed(GLFW_KEY_V, false)) {
      camera_.mode =
          camera_.mode == editor::Camera::Mode::Orbit ? editor::Camera::Mode::Fly : editor::Camera::Mode::Orbit;
      set_status(
          camera_.mode == editor::Camera::Mode::Orbit ? "orbit camera" : "fly camera: drag to look, WASD/QE to fly",
          false);
    }
  }
  // A gesture (drag, fly, zoom keys, wheel notches) becomes one document edit when it ends.
  if (moved) camera_gesture_ = true;
  const bool held = ImGui::IsMouseDown(ImGuiMouseButton_Left) || ImGui::IsMouseDown(ImGuiMouseButton_Right);
  if (camera_gesture_ && !moved && !held) commit_camera();
  if (options_.orbit_demo) {  // a measurement, not an edit
    camera_.orbit(4.0, 0.0);
    moved = true;
  }
  if (moved) push_camera();
  return moved;
}

}  // namespace fx::viewer
