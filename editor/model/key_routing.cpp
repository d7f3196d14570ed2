// SPDX-License-Identifier: MIT
// Key routing rules (key_routing.h).
#include "model/key_routing.h"

#include <algorithm>

namespace fx::editor {

bool key_ends_text_edit(const RoutingState& s) {
  return !s.popup_open && s.text_field_active && s.code_editor_active && s.hovered != KeyTarget::Inspector;
}

KeyTarget route_keys(const RoutingState& s) {
  if (s.popup_open) return KeyTarget::Popup;
  if (s.text_field_active && !key_ends_text_edit(s)) return KeyTarget::TextField;
  return s.hovered;
}

void KeyOwners::update(const InputFrame& frame, KeyTarget target) {
  for (int key : frame.released) owners_.erase(key);
  for (int key : frame.pressed) owners_[key] = target;
}

bool KeyOwners::held_for(const InputQueue& queue, int key, KeyTarget target) const {
  auto it = owners_.find(key);
  return queue.key_down(key) && it != owners_.end() && it->second == target;
}

bool KeyOwners::pressed_for(const InputFrame& frame, int key, KeyTarget target) const {
  auto it = owners_.find(key);
  return std::find(frame.pressed.begin(), frame.pressed.end(), key) != frame.pressed.end() && it != owners_.end() &&
         it->second == target;
}

}  // namespace fx::editor
