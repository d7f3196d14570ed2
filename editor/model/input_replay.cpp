// SPDX-License-Identifier: MIT
// Replay files -> per-frame input states.
#include "model/input_replay.h"

#include <sstream>
#include <stdexcept>

namespace fx::editor {

std::vector<ReplayFrame> parse_replay(const std::string& text, const std::string& filename) {
  std::vector<ReplayFrame> frames;
  ReplayFrame state;  // carried from frame to frame
  auto emit = [&] {
    frames.push_back(state);
    state.wheel = 0;
    state.text.clear();
    state.screenshot.clear();
    state.wait_for_file.clear();
    state.sleep_seconds = 0;
    state.set_clipboard = false;
    state.clipboard.clear();
    state.throw_message.clear();
    state.dropped.clear();
    state.bursts.clear();
  };
  std::istringstream lines(text);
  std::string line;
  for (int number = 1; std::getline(lines, line); ++number) {
    if (auto hash = line.find('#'); hash != std::string::npos) line.resize(hash);
    std::istringstream in(line);
    std::string op;
    if (!(in >> op)) continue;
    auto fail = [&](const std::string& why) {
      throw std::invalid_argument(filename + ":" + std::to_string(number) + ": " + why + " (in '" + line + "')");
    };
    auto button = [&](const std::string& name) -> int {
      if (name == "left") return 0;
      if (name == "right") return 1;
      if (name == "middle") return 2;
      fail("unknown mouse button '" + name + "'");
      return 0;
    };
    if (op == "wait") {
      int n = 0;
      if (!(in >> n) || n < 0) fail("wait needs a frame count");
      for (int i = 0; i < n; ++i) emit();
    } else if (op == "move") {
      if (!(in >> state.mouse_x >> state.mouse_y)) fail("move needs X Y");
      emit();
    } else if (op == "down" || op == "up") {
      std::string b;
      in >> b;
      double x, y;
      if (in >> x >> y) state.mouse_x = x, state.mouse_y = y;  // moved and pressed within one frame
      state.buttons[button(b)] = op == "down";
      emit();
    } else if (op == "drag") {
      double x0, y0, x1, y1;
      int steps = 8, b = 0;
      if (!(in >> x0 >> y0 >> x1 >> y1)) fail("drag needs X0 Y0 X1 Y1");
      for (std::string word; in >> word;) {
        if (word == "ctrl") state.ctrl = true;
        else if (word == "shift") state.shift = true;
        else if (word == "left" || word == "right" || word == "middle") b = button(word);
        else if (word.find_first_not_of("0123456789") == std::string::npos) steps = std::stoi(word);
        else fail("unknown drag option '" + word + "'");
      }
      state.mouse_x = x0;
      state.mouse_y = y0;
      emit();
      state.buttons[b] = true;
      emit();
      for (int i = 1; i <= std::max(1, steps); ++i) {
        state.mouse_x = x0 + (x1 - x0) * i / std::max(1, steps);
        state.mouse_y = y0 + (y1 - y0) * i / std::max(1, steps);
        emit();
      }
      state.buttons[b] = false;
      emit();
      state.ctrl = state.shift = false;
    } else if (op == "wheel") {
      if (!(in >> state.wheel)) fail("wheel needs DY");
      emit();
    } else if (op == "key" || op == "hold") {
      std::string name, mod;
      if (!(in >> name)) fail(op + " needs a key name");
      int n = 1;
      if (op == "hold" && !(in >> n)) fail("hold needs a frame count");
      while (in >> mod) {
        if (mod == "ctrl") state.ctrl = true;
        else if (mod == "shift") state.shift = true;
        else fail("unknown modifier '" + mod + "'");
      }
      state.keys.insert(name);
      for (int i = 0; i < n; ++i) emit();
      state.keys.erase(name);
      state.ctrl = state.shift = false;
      emit();
    } else if (op == "key-text") {
      std::string name, rest;
      if (!(in >> name)) fail("key-text needs a key name and text");
      std::getline(in >> std::ws, rest);
      state.keys.insert(name);
      state.text = rest;
      emit();
      state.keys.erase(name);
      emit();
    } else if (op == "tap") {
      ReplayBurst tap;
      if (!(in >> tap.key)) fail("tap needs a key name");
      for (std::string mod; in >> mod;) {
        if (mod == "ctrl") tap.ctrl = true;
        else if (mod == "shift") tap.shift = true;
        else fail("unknown modifier '" + mod + "'");
      }
      state.bursts.push_back(tap);
      emit();
    } else if (op == "type") {
      std::string rest;
      std::getline(in >> std::ws, rest);
      ReplayBurst typing;
      for (size_t i = 0; i < rest.size(); ++i) {
        if (rest[i] != '\\' || i + 1 == rest.size()) {
          typing.text += rest[i];
          continue;
        }
        const char c = rest[++i];
        if (c == 'n') typing.text += '\n';
        else if (c == 't') typing.text += '\t';
        else if (c == '\\') typing.text += '\\';
        else fail(std::string("unknown escape '\\") + c + "' (\\n, \\t and \\\\ are known)");
      }
      if (typing.text.empty()) fail("type needs text");
      state.bursts.push_back(typing);
      emit();
    } else if (op == "text") {
      std::string rest;
      std::getline(in >> std::ws, rest);
      state.text = rest;
      emit();
    } else if (op == "clipboard") {
      std::getline(in >> std::ws, state.clipboard);
      state.set_clipboard = true;
      emit();
    } else if (op == "drop") {
      if (!(in >> state.dropped)) fail("drop needs a path");
      emit();
    } else if (op == "throw") {
      std::getline(in >> std::ws, state.throw_message);
      if (state.throw_message.empty()) fail("throw needs a message");
      emit();
    } else if (op == "screenshot") {
      if (!(in >> state.screenshot)) fail("screenshot needs a path");
      emit();
    } else if (op == "wait-file") {
      if (!(in >> state.wait_for_file)) fail("wait-file needs a path");
      emit();
    } else if (op == "sleep") {
      if (!(in >> state.sleep_seconds) || state.sleep_seconds < 0) fail("sleep needs seconds");
      emit();
    } else {
      fail("unknown command '" + op + "'");
    }
  }
  return frames;
}

}  // namespace fx::editor
