// SPDX-License-Identifier: MIT
// The input queue's frame rules (input_queue.h).
#include "model/input_queue.h"

#include <bitset>

namespace fx::editor {

InputFrame InputQueue::take_frame() {
  InputFrame frame;
  std::bitset<kKeys> key_changed;
  bool button_changed = false, other_key_changed = false, other_key_pressed = false, scrolled = false;
  std::bitset<kButtons> buttons_changed;
  while (!events_.empty()) {
    const InputEvent& e = events_.front();
    switch (e.type) {
      case InputEvent::Type::Key: {
        if (e.code < 0 || e.code >= kKeys) break;  // no slot for it: dropped
        const size_t k = static_cast<size_t>(e.code);
        if (keys_[k] == e.down) break;  // a repeat
        if (key_changed[k]) return frame;
        if (e.kind == KeyKind::Modifier && other_key_changed) return frame;
        keys_[k] = e.down;
        key_changed[k] = true;
        if (e.kind != KeyKind::Modifier) {
          other_key_changed = true;
          if (e.down) {
            frame.pressed.push_back(e.code);
            if (e.kind == KeyKind::Other) other_key_pressed = true;
          }
        }
        if (!e.down) frame.released.push_back(e.code);
        break;
      }
      case InputEvent::Type::Char:
        if (other_key_pressed || button_changed) return frame;
        frame.chars.push_back(static_cast<unsigned>(e.code));
        break;
      case InputEvent::Type::Button: {
        if (e.code < 0 || e.code >= kButtons) break;
        const size_t b = static_cast<size_t>(e.code);
        if (buttons_[b] == e.down) break;
        if (buttons_changed[b]) return frame;
        buttons_[b] = e.down;
        buttons_changed[b] = true;
        button_changed = true;
        break;
      }
      case InputEvent::Type::Scroll:
        if (button_changed) return frame;
        frame.wheel_x += e.x;
        frame.wheel_y += e.y;
        scrolled = true;
        break;
      case InputEvent::Type::Move:
        if (button_changed || !frame.pressed.empty() || !frame.chars.empty() || scrolled) return frame;
        cursor_x_ = e.x;
        cursor_y_ = e.y;
        has_cursor_ = true;
        frame.moved = true;
        break;
    }
    events_.pop_front();
    ++frame.events;
  }
  return frame;
}

}  // namespace fx::editor
