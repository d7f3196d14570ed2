// SPDX-License-Identifier: MIT
#include "model/shortcuts.h"

#include <array>

namespace fx::editor {

namespace {

constexpr std::array kPanel = {
    PanelShortcut{"W A S D Q E (Shift: x4)", "fly", "", "", ""},
    PanelShortcut{"+ - PageUp PageDown", "zoom", "", "", ""},
    PanelShortcut{"F", "frame the fractal", "frame the selection (all when none)", "", ""},
    PanelShortcut{"V", "orbit / fly", "", "", ""},
    PanelShortcut{"Space", "play / pause", "add menu at the mouse", "play / pause", "play / pause"},
    PanelShortcut{"Left / Right (Shift: ends)", "step a frame", "", "step a frame", "step a frame"},
    PanelShortcut{"Delete, Backspace", "", "delete the selected nodes", "", "delete the selected key"},
    PanelShortcut{"X", "", "delete the selected nodes", "", ""},
    PanelShortcut{"Home", "", "frame all nodes", "", ""},
    PanelShortcut{"Tab", "", "enter the selected group / leave it", "next field", ""},
    PanelShortcut{"Esc", "", "leave the group", "", ""},
    PanelShortcut{"Ctrl+A, Ctrl+C, Ctrl+V, Ctrl+D", "", "select all, copy, paste, duplicate", "", ""},
    PanelShortcut{"Ctrl+G, Ctrl+Alt+G", "", "group, ungroup", "", ""},
    PanelShortcut{"F2", "", "rename the node under the mouse (else the selected one)", "", ""},
};

constexpr std::array kGlobal = {
    GlobalShortcut{"Ctrl+Z", "undo"},
    GlobalShortcut{"Ctrl+Shift+Z, Ctrl+Y", "redo"},
    GlobalShortcut{"Ctrl+N", "new graph (from the template)"},
    GlobalShortcut{"Ctrl+O", "open"},
    GlobalShortcut{"Ctrl+S", "save (a template or a new graph: save as)"},
    GlobalShortcut{"Ctrl+Shift+S", "save as"},
    GlobalShortcut{"Ctrl+Q", "quit (asks about unsaved changes)"},
    GlobalShortcut{"Ctrl+L", "Library"},
    GlobalShortcut{"Ctrl+Shift+M", "Problems"},
    GlobalShortcut{"F1", "this table (Help > Keyboard shortcuts)"},
    GlobalShortcut{"F12", "screenshot (render to a PNG that carries the graph)"},
};

}  // namespace

std::span<const PanelShortcut> panel_shortcuts() { return kPanel; }
std::span<const GlobalShortcut> global_shortcuts() { return kGlobal; }

}  // namespace fx::editor
