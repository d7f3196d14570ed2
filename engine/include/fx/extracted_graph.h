// SPDX-License-Identifier: MIT
#pragma once
// What `fxplorer extract` hands on: the graph text a render or a page someone sent carries.
#include <string>
#include <string_view>

namespace fx {

// The same JSON with no control character a terminal acts on: DEL and the C1 controls (U+0080 to
// U+009F, which some terminals read as ESC sequences) inside strings become \u escapes, and
// carriage returns between values are dropped. Every other byte, \n and \t included, is kept, so
// a graph fxplorer wrote comes out byte for byte. `json` must be valid JSON (C0 controls cannot
// be raw inside its strings; outside them only \t, \n and \r can appear).
std::string without_terminal_controls(std::string_view json);

// `text` read as a graph (parse_graph_structure: the bounded JSON reader, the format and the
// fields; no node library), then without_terminal_controls. Throws InputError naming `source`.
std::string checked_extracted_graph(std::string_view text, const std::string& source);

}  // namespace fx
