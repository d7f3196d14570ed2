// SPDX-License-Identifier: MIT
#include "viewer/viewer_window.h"

#include <epoxy/gl.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <stdexcept>
#include <utility>

namespace fx::viewer {

namespace {

std::vector<std::string> dropped_files;
void on_drop(GLFWwindow*, int count, const char** paths) {
  for (int i = 0; i < count; ++i) dropped_files.emplace_back(paths[i]);
}

editor::InputQueue input_queue;
bool window_input_ignored = false;

// These replace the ImGui backend's key, char, button and scroll callbacks (they are not chained:
// the backend's would write the state at once); its focus, cursor-enter and monitor callbacks
// stay. GLFW's key repeats are dropped: ImGui repeats held keys itself.
void on_key(GLFWwindow*, int key, int, int action, int) {
  if (window_input_ignored || action == GLFW_REPEAT) return;
  input_queue.push(editor::InputEvent::key(key, action == GLFW_PRESS, ViewerWindow::key_kind(key)));
}
void on_char(GLFWwindow*, unsigned int c) {
  if (!window_input_ignored) input_queue.push(editor::InputEvent::character(c));
}
void on_button(GLFWwindow*, int button, int action, int) {
  if (!window_input_ignored) input_queue.push(editor::InputEvent::button(button, action == GLFW_PRESS));
}
void on_scroll(GLFWwindow*, double dx, double dy) {
  if (!window_input_ignored) input_queue.push(editor::InputEvent::scroll(dx, dy));
}
void on_cursor(GLFWwindow*, double x, double y) {
  if (!window_input_ignored) input_queue.push(editor::InputEvent::move(x, y));
}

}  // namespace

ViewerWindow::ViewerWindow(int width, int height, bool no_vsync) {
  if (!glfwInit()) throw std::runtime_error("cannot initialise GLFW (is there a display? try xvfb-run)");
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 5);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  window_ = glfwCreateWindow(width, height, "fxplorer", nullptr, nullptr);
  if (!window_) {
    glfwTerminate();
    throw std::runtime_error("cannot open a window with an OpenGL 4.5 core context");
  }
  glfwMakeContextCurrent(window_);
  glfwSwapInterval(no_vsync ? 0 : 1);
  glfwSetDropCallback(window_, on_drop);

  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // layout comes from the window size, not a file in the cwd
  ImGui::StyleColorsDark();
}

void ViewerWindow::start_backends() {
  ImGui_ImplGlfw_InitForOpenGL(window_, true);
  glfwSetKeyCallback(window_, on_key);
  glfwSetCharCallback(window_, on_char);
  glfwSetMouseButtonCallback(window_, on_button);
  glfwSetScrollCallback(window_, on_scroll);
  glfwSetCursorPosCallback(window_, on_cursor);
  ImGui_ImplOpenGL3_Init("#version 450 core");
  backends_ = true;
}

ViewerWindow::~ViewerWindow() {
  if (backends_) {
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
  }
  ImGui::DestroyContext();
  glfwDestroyWindow(window_);
  glfwTerminate();
}

GLFWwindow* create_worker_context(GLFWwindow* share, const char* title) {
  glfwDefaultWindowHints();
  glfwWindowHint(GLFW_VISIBLE, GLFW_FALSE);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);  // the renderer's GL 4.5 core, as the viewer's
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 5);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  GLFWwindow* context = share ? glfwCreateWindow(1, 1, title, nullptr, share) : nullptr;
  glfwDefaultWindowHints();
  if (share) glfwMakeContextCurrent(share);
  return context;
}

std::vector<std::string> ViewerWindow::take_dropped() { return std::exchange(dropped_files, {}); }
void ViewerWindow::queue_dropped(const std::string& path) { dropped_files.push_back(path); }
editor::InputQueue& ViewerWindow::input() { return input_queue; }
void ViewerWindow::ignore_window_input(bool ignore) { window_input_ignored = ignore; }

editor::KeyKind ViewerWindow::key_kind(int key) {
  if (key >= GLFW_KEY_LEFT_SHIFT && key <= GLFW_KEY_RIGHT_SUPER) return editor::KeyKind::Modifier;
  if (key >= GLFW_KEY_SPACE && key <= GLFW_KEY_WORLD_2) return editor::KeyKind::Text;
  if (key >= GLFW_KEY_KP_0 && key <= GLFW_KEY_KP_EQUAL && key != GLFW_KEY_KP_ENTER) return editor::KeyKind::Text;
  return editor::KeyKind::Other;
}

}  // namespace fx::viewer
