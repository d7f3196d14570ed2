// SPDX-License-Identifier: MIT
#pragma once
// The viewer's keys, written once: Help > Keyboard shortcuts (F1) draws these tables, and the two
// tables in docs/viewer.md are checked against them (tests/test_shortcuts.cpp), so neither the
// window nor the page can fall behind the other. Where a key goes is key_routing.h's rule.
#include <span>
#include <string_view>

namespace fx::editor {

// One key and what it does with the mouse over each panel ("" = nothing there).
struct PanelShortcut {
  std::string_view key, picture, canvas, inspector, timeline;
};

// A key that acts everywhere but in a text field being edited or a popup.
struct GlobalShortcut {
  std::string_view key, does;
};

std::span<const PanelShortcut> panel_shortcuts();
std::span<const GlobalShortcut> global_shortcuts();

}  // namespace fx::editor
