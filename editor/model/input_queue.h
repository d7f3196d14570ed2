// SPDX-License-Identifier: MIT
#pragma once
// The viewer's input queue: every key, character, mouse button, scroll and cursor event the
// window system delivers (or a replay file makes) is queued in order and handed to the UI a frame
// at a time, at most one press or release per key and per button in a frame, the rule of ImGui
// 1.87's event queue. ImGui 1.86 (Debian's) reads the key state once per frame, so a tap whose
// press and release both arrive between two frames never reached it; through the queue it is
// down on one frame and up on the next, whatever the frame time. No window and no GL here: the
// viewer's GLFW callbacks (editor/viewer/viewer_window.cpp) push, the frame loop takes.
#include <array>
#include <cstddef>
#include <deque>
#include <vector>

namespace fx::editor {

// What a key does to text, as far as the queue's ordering rules care.
enum class KeyKind {
  Other,     // Enter, Backspace, Delete, Tab, arrows, F-keys...: act on their own, also in text fields
  Modifier,  // Shift, Ctrl, Alt, Super
  Text,      // printable keys (letters, digits, Space, punctuation): their character comes as a Char event
};

struct InputEvent {
  enum class Type { Key, Char, Button, Scroll, Move };
  Type type = Type::Key;
  int code = 0;  // Key: the window system's key code; Button: 0 left, 1 right, 2 middle; Char: code point
  bool down = false;
  KeyKind kind = KeyKind::Other;
  double x = 0, y = 0;  // Move: the cursor in window pixels; Scroll: the offsets

  static InputEvent key(int code, bool down, KeyKind kind) { return {Type::Key, code, down, kind, 0, 0}; }
  static InputEvent character(unsigned code_point) {
    return {Type::Char, static_cast<int>(code_point), false, KeyKind::Other, 0, 0};
  }
  static InputEvent button(int b, bool down) { return {Type::Button, b, down, KeyKind::Other, 0, 0}; }
  static InputEvent scroll(double dx, double dy) { return {Type::Scroll, 0, false, KeyKind::Other, dx, dy}; }
  static InputEvent move(double x, double y) { return {Type::Move, 0, false, KeyKind::Other, x, y}; }
};

// What one frame takes from the queue; the state after it is InputQueue's.
struct InputFrame {
  std::vector<int> pressed, released;  // key codes that went down / up in this frame, in order
  std::vector<unsigned> chars;         // typed characters, in order
  double wheel_x = 0, wheel_y = 0;
  bool moved = false;  // a cursor event was taken
  size_t events = 0;   // events taken (no-ops included)
  // A key that is not a modifier went down (the keys routed by hover act on presses).
  bool any_press() const { return !pressed.empty(); }
};

class InputQueue {
 public:
  static constexpr int kKeys = 512;   // ImGui 1.86's io.KeysDown (GLFW's codes reach 348)
  static constexpr int kButtons = 5;  // ImGui's io.MouseDown

  // Queues one event; repeats (a press of a key that is already down, a release of one that is
  // up) are kept and taken as no-ops, so they cannot reorder what follows them.
  void push(const InputEvent& e) { events_.push_back(e); }

  // Takes the events of one frame, in order, stopping before the first one that would break a
  // rule (it stays queued for the next frame):
  //   - a key or a button changes at most once per frame: a tap is down on one frame, up on
  //     the next;
  //   - a modifier does not change after another key did (Ctrl pressed after S is not Ctrl+S);
  //   - a character does not follow the press of a non-text key or a button change (ImGui's
  //     text field takes a frame's characters before its keys: Enter then "c" would type "c\n");
  //   - the cursor does not move after a button change, a key press, a character or a scroll,
  //     so each is seen where it happened (keys and typing go to the panel under the mouse);
  //   - a scroll does not follow a button change.
  InputFrame take_frame();

  bool key_down(int code) const { return code >= 0 && code < kKeys && keys_[static_cast<size_t>(code)]; }
  bool button_down(int b) const { return b >= 0 && b < kButtons && buttons_[static_cast<size_t>(b)]; }
  // The cursor after the last event taken; has_cursor() is false until a Move was taken.
  bool has_cursor() const { return has_cursor_; }
  double cursor_x() const { return cursor_x_; }
  double cursor_y() const { return cursor_y_; }
  size_t pending() const { return events_.size(); }

 private:
  std::deque<InputEvent> events_;
  std::array<bool, kKeys> keys_{};
  std::array<bool, kButtons> buttons_{};
  bool has_cursor_ = false;
  double cursor_x_ = 0, cursor_y_ = 0;
};

}  // namespace fx::editor
