// SPDX-License-Identifier: MIT
#pragma once
// Where the viewer's keys go (docs/viewer.md, "Keys go where the mouse is"): an open popup or
// prompt takes every key; a one-line text field being edited keeps them wherever the mouse is;
// otherwise a key goes to the panel under the mouse (the code editor too: typing reaches it only
// while the mouse is over the inspector, and a key pressed elsewhere ends its edit). A key
// belongs to where it was pressed until it is released, so a key that answered a prompt (D:
// Discard) never flies the camera, however long it is held after the prompt closed. No window
// here: the viewer says what is open and what is under the mouse (editor/viewer/viewer_input.cpp).
#include <map>

#include "model/input_queue.h"

namespace fx::editor {

enum class KeyTarget {
  Picture,    // no panel under the mouse: the camera (fly keys, F, V, +/-) and the timeline's keys
  Canvas,     // the Nodes panel
  Inspector,  // the inspector (its sliders, and the code editor once it is being edited)
  Timeline,   // the timeline panel
  Panel,      // any other panel (Library, Problems, the main menu bar, the status line)
  TextField,  // a text field being edited
  Popup,      // a popup, menu or prompt
};

struct RoutingState {
  bool popup_open = false;                 // a popup, a menu or a modal prompt is open
  bool text_field_active = false;          // a text field is being edited (the code editor included)
  bool code_editor_active = false;         // ...and it is the code editor
  KeyTarget hovered = KeyTarget::Picture;  // the panel under the mouse (Picture when none)
};

// Where this frame's key presses go.
KeyTarget route_keys(const RoutingState& s);
// Whether a key pressed now ends the current text edit (the code editor's, with the mouse
// outside the inspector): the key then goes to the panel under the mouse instead.
bool key_ends_text_edit(const RoutingState& s);

// Which target each held key was pressed for.
class KeyOwners {
 public:
  // After a frame's input: its presses belong to `target`, its releases free their keys.
  void update(const InputFrame& frame, KeyTarget target);
  // Whether `key` is held for `target` (a key held since before the queue saw it has no owner).
  bool held_for(const InputQueue& queue, int key, KeyTarget target) const;
  // Whether `key` went down in this frame for `target`.
  bool pressed_for(const InputFrame& frame, int key, KeyTarget target) const;

 private:
  std::map<int, KeyTarget> owners_;
};

}  // namespace fx::editor
