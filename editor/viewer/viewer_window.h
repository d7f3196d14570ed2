// SPDX-License-Identifier: MIT
#pragma once
// The viewer's window: GLFW with an OpenGL 4.5 core context, the ImGui context and its GLFW and
// OpenGL backends, and the files dropped on the window. One per process (GLFW's callbacks are
// global); everything GL is made after it and destroyed before it. Keys, characters, mouse
// buttons, the wheel and the cursor do not go to ImGui's GLFW backend, which writes them into
// ImGui's state at once (a tap between two frames was lost): they go into the input queue
// (editor/model/input_queue.h), which the frame loop hands to ImGui a frame at a time.
#include <string>
#include <vector>

#include "model/input_queue.h"

struct GLFWwindow;

namespace fx::viewer {

class ViewerWindow {
 public:
  // Throws std::runtime_error when no window or context can be made. `no_vsync`: frames as fast
  // as they come (tests, replays, measurements) instead of the display's rate.
  ViewerWindow(int width, int height, bool no_vsync);
  ~ViewerWindow();
  ViewerWindow(const ViewerWindow&) = delete;
  ViewerWindow& operator=(const ViewerWindow&) = delete;

  // After the fonts are in ImGui's atlas: the backends build their GL objects from it.
  void start_backends();
  GLFWwindow* get() const { return window_; }
  // Paths dropped on the window since the last call (and those a replay queued).
  std::vector<std::string> take_dropped();
  static void queue_dropped(const std::string& path);
  // The window's input events, in order; a replay pushes its own here.
  static editor::InputQueue& input();
  // Replays: the window's own input events are dropped (the replay is the only input).
  static void ignore_window_input(bool ignore);
  // The kind of a GLFW key for the queue's ordering rules.
  static editor::KeyKind key_kind(int glfw_key);

 private:
  GLFWwindow* window_ = nullptr;
  bool backends_ = false;
};

// A hidden 1x1 window whose GL 4.5 core context shares `share`'s objects, for a worker thread to
// make current (the baker, the Library's thumbnails). GLFW windows are made on the main thread:
// call there, with `share` current; it is current again on return. nullptr when none can be made.
GLFWwindow* create_worker_context(GLFWwindow* share, const char* title);

}  // namespace fx::viewer
