// SPDX-License-Identifier: MIT
#pragma once
// Scripted input for tests: a replay file of mouse and key events, turned into the complete
// input state of each frame, which the viewer feeds to ImGui and the camera in place of GLFW's.
// One command per line (one frame each unless said); '#' starts a comment:
//   wait N                  N frames with no change
//   move X Y                mouse to window pixel (X, Y)
//   down BUTTON [X Y] / up BUTTON [X Y]   left | right | middle; with X Y the mouse also moves
//                           there on that frame (a press after travel, as a slow frame sees it)
//   drag X0 Y0 X1 Y1 [N] [left|right|middle] [ctrl] [shift]
//                           move, press the button (left), N moves (default 8), release; the
//                           modifiers are held for the whole drag
//   wheel DY                one wheel step of DY notches (positive = away from the user)
//   key NAME [ctrl] [shift] press on this frame, release on the next: a..z, 0..9, delete,
//                           backspace, tab, enter, escape, space, f1..f12, up/down/left/right,
//                           home, end
//   hold NAME N [shift]     hold a key for N frames (fly with w, a, s, d, q, e)
//   text STRING             typed characters (search boxes), all seen on one frame
//   tap NAME [ctrl] [shift] a press and its release (and the modifiers') arriving together
//                           between two frames, as a 0 ms tap does: the input queue shows the
//                           press on one frame and the release on the next
//   type STRING             typing as a keyboard makes it, all arriving between two frames: for
//                           each character its key's press, the character and the release
//                           (Shift around capitals); "\n" is Enter, "\t" Tab, "\\" a backslash
//   key-text NAME STRING    press NAME and type STRING on the same frame (a slow frame that
//                           caught a key and the typing after it), release on the next
//   screenshot PATH         write a screenshot of the window at this frame
//   wait-file PATH          keep drawing frames (same input) until PATH exists (test sync)
//   sleep SECONDS           keep drawing frames for SECONDS of wall time
//   clipboard TEXT          put TEXT (the rest of the line) on the system clipboard
//   drop PATH               PATH dropped onto the window (as from a file manager)
//   throw TEXT              the viewer throws std::runtime_error(TEXT) mid-frame, inside a panel
//                           (tests the frame's exception boundary)
#include <array>
#include <set>
#include <string>
#include <vector>

namespace fx::editor {

// A tap (key NAME with modifiers) or typing (text) queued whole before one frame.
struct ReplayBurst {
  std::string key;  // "" for typing
  bool ctrl = false, shift = false;
  std::string text;  // typing, escapes resolved
};

struct ReplayFrame {
  double mouse_x = 0, mouse_y = 0;
  std::array<bool, 3> buttons{false, false, false};  // left, right, middle
  double wheel = 0;
  std::set<std::string> keys;  // held key names
  bool ctrl = false, shift = false;
  std::string text;
  std::string screenshot;     // "" = none
  std::string wait_for_file;  // hold this frame until the file exists
  double sleep_seconds = 0;   // hold this frame for this long
  bool set_clipboard = false;
  std::string clipboard;
  std::string throw_message;        // "" = none
  std::string dropped;              // a file dropped onto the window ("" = none)
  std::vector<ReplayBurst> bursts;  // taps and typing queued before this frame
};

// Throws std::invalid_argument naming the line on a malformed command.
std::vector<ReplayFrame> parse_replay(const std::string& text, const std::string& filename);

}  // namespace fx::editor
