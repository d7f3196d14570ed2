// SPDX-License-Identifier: MIT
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

void push_typing(const std::string& text, editor::InputQueue& q) {
  using editor::InputEvent;
  using editor::KeyKind;
  for (unsigned char c : text) {
    if (c == '\n' || c == '\t') {
      const int key = c == '\n' ? GLFW_KEY_ENTER : GLFW_KEY_TAB;
      q.push(InputEvent::key(key, true, KeyKind::Other));
      q.push(InputEvent::key(key, false, KeyKind::Other));
      continue;
    }
    int key = -1;
    if (std::isalpha(c)) key = GLFW_KEY_A + (std::tolower(c) - 'a');
    else if (std::isdigit(c)) key = GLFW_KEY_0 + (c - '0');
    else if (c == ' ') key = GLFW_KEY_SPACE;
    const bool shift = std::isupper(c);
    if (shift) q.push(InputEvent::key(GLFW_KEY_LEFT_SHIFT, true, KeyKind::Modifier));
    if (key >= 0) q.push(InputEvent::key(key, true, KeyKind::Text));
    q.push(InputEvent::character(c));  // punctuation: the character alone (its key varies by layout)
    if (key >= 0) q.push(InputEvent::key(key, false, KeyKind::Text));
    if (shift) q.push(InputEvent::key(GLFW_KEY_LEFT_SHIFT, false, KeyKind::Modifier));
  }
}

}  // namespace

int ReplayDriver::key_code(const std::string& name) {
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
  pushed_ = 0;
  last_ = {};
}

void ReplayDriver::push_input(const editor::ReplayFrame& f, editor::InputQueue& q) {
  using editor::InputEvent;
  using editor::KeyKind;
  if (pushed_ > at_) return;  // a held step: queued on its first frame
  const bool first = pushed_ == 0;
  pushed_ = at_ + 1;
  auto modifier = [&](int key, bool was, bool now) {
    if (was != now || (first && now)) q.push(InputEvent::key(key, now, KeyKind::Modifier));
  };
  modifier(GLFW_KEY_LEFT_CONTROL, last_.ctrl, f.ctrl);
  modifier(GLFW_KEY_LEFT_SHIFT, last_.shift, f.shift);
  if (first || f.mouse_x != last_.mouse_x || f.mouse_y != last_.mouse_y) q.push(InputEvent::move(f.mouse_x, f.mouse_y));
  for (int b = 0; b < 3; ++b)
    if (f.buttons[b] != last_.buttons[b]) q.push(InputEvent::button(b, f.buttons[b]));
  auto kind = [](const std::string& name, int code) {
    return name.size() == 1 || code == GLFW_KEY_SPACE ? KeyKind::Text : KeyKind::Other;
  };
  for (const auto& k : last_.keys)
    if (!f.keys.count(k))
      if (int code = key_code(k); code >= 0) q.push(InputEvent::key(code, false, kind(k, code)));
  for (const auto& k : f.keys)
    if (!last_.keys.count(k))
      if (int code = key_code(k); code >= 0) q.push(InputEvent::key(code, true, kind(k, code)));
  if (f.wheel != 0) q.push(InputEvent::scroll(0, f.wheel));
  for (unsigned char c : f.text) q.push(InputEvent::character(c));
  for (const editor::ReplayBurst& b : f.bursts) {
    if (b.key.empty()) {
      push_typing(b.text, q);
      continue;
    }
    const int code = key_code(b.key);
    if (code < 0) continue;
    if (b.ctrl) q.push(InputEvent::key(GLFW_KEY_LEFT_CONTROL, true, KeyKind::Modifier));
    if (b.shift) q.push(InputEvent::key(GLFW_KEY_LEFT_SHIFT, true, KeyKind::Modifier));
    q.push(InputEvent::key(code, true, kind(b.key, code)));
    q.push(InputEvent::key(code, false, kind(b.key, code)));
    if (b.shift) q.push(InputEvent::key(GLFW_KEY_LEFT_SHIFT, false, KeyKind::Modifier));
    if (b.ctrl) q.push(InputEvent::key(GLFW_KEY_LEFT_CONTROL, false, KeyKind::Modifier));
  }
  last_ = f;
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
