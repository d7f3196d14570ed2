#include "viewer/replay_driver.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>

#include "fx/diagnostics.h"

namespace fx::viewer {

namespace fs = std::filesystem;

namespace {

int glfw_key(const std::string& name) {
  if (name.size() == 1 && std::isalpha(static_cast<unsigned char>(name[0])))
    return GLFW_KEY_A + (std::tolower(name[0]) - 'a');
  if (name.size() == 1 && std::isdigit(static_cast<unsigned char>(name[0]))) return GLFW_KEY_0 + (name[0] - '0');
  if (name.size() >= 2 && name[0] == 'f' && std::isdigit(static_cast<unsigned char>(name[1])))
    return GLFW_KEY_F1 + std::atoi(name.c_str() + 1) - 1;
  static const std::map<std::string, int> named = {
      {"delete", GLFW_KEY_DELETE}, {"backspace", GLFW_KEY_BACKSPACE}, {"tab", GLFW_KEY_TAB},
      {"enter", GLFW_KEY_ENTER},   {"escape", GLFW_KEY_ESCAPE},       {"space", GLFW_KEY_SPACE},
      {"up", GLFW_KEY_UP},         {"down", GLFW_KEY_DOWN},           {"left", GLFW_KEY_LEFT},
      {"right", GLFW_KEY_RIGHT},   {"pageup", GLFW_KEY_PAGE_UP},      {"pagedown", GLFW_KEY_PAGE_DOWN},
      {"plus", GLFW_KEY_EQUAL},    {"minus", GLFW_KEY_MINUS},         {"home", GLFW_KEY_HOME},
      {"end", GLFW_KEY_END}};
  auto it = named.find(name);
  return it == named.end() ? -1 : it->second;
}

}  // namespace

void ReplayDriver::load(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw InputError({{file.string(), 0, 0, "", "", "cannot open the replay file"}});
  std::stringstream text;
  text << in.rdbuf();
  try {
    frames_ = editor::parse_replay(text.str(), file.string());
  } catch (const std::invalid_argument& e) {
    throw InputError({{file.string(), 0, 0, "", "", e.what()}});
  }
  at_ = 0;
}

void ReplayDriver::apply_input(const editor::ReplayFrame& f) {
  ImGuiIO& io = ImGui::GetIO();
  io.MousePos = {static_cast<float>(f.mouse_x), static_cast<float>(f.mouse_y)};
  for (int i = 0; i < 3; ++i) io.MouseDown[i] = f.buttons[i];
  io.MouseWheel = static_cast<float>(f.wheel);
  std::fill(std::begin(io.KeysDown), std::end(io.KeysDown), false);
  for (const auto& k : f.keys)
    if (int code = glfw_key(k); code >= 0) io.KeysDown[code] = true;
  io.KeyCtrl = f.ctrl;
  io.KeyShift = f.shift;
  io.KeyAlt = io.KeySuper = false;
  if (!f.text.empty()) io.AddInputCharactersUTF8(f.text.c_str());
  if (f.set_clipboard) ImGui::SetClipboardText(f.clipboard.c_str());
}

bool ReplayDriver::end_frame() {
  const editor::ReplayFrame* s = step();
  if (!s) return false;
  bool hold = false;
  if (!s->wait_for_file.empty() && !fs::exists(s->wait_for_file)) hold = true;
  if (s->sleep_seconds > 0) {
    if (!holding_) {
      holding_ = true;
      hold_since_ = std::chrono::steady_clock::now();
    }
    if (std::chrono::duration<double>(std::chrono::steady_clock::now() - hold_since_).count() < s->sleep_seconds)
      hold = true;
  }
  if (!hold) {
    ++at_;
    holding_ = false;
  }
  return hold;
}

}  // namespace fx::viewer
