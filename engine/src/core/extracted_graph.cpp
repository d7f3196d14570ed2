// SPDX-License-Identifier: MIT
// extract's checks of a graph taken out of a file (fx/extracted_graph.h).
#include "fx/extracted_graph.h"

#include <cstdio>

#include "fx/graph_io.h"

namespace fx {

std::string without_terminal_controls(std::string_view json) {
  std::string out;
  out.reserve(json.size());
  bool in_string = false, escaped = false;
  auto escape = [&](unsigned code) {
    char buf[8];
    std::snprintf(buf, sizeof buf, "\\u%04x", code);
    out += buf;
  };
  for (size_t i = 0; i < json.size(); ++i) {
    const auto c = static_cast<unsigned char>(json[i]);
    if (!in_string) {
      if (c == '"') in_string = true;
      if (c == '\r') continue;  // whitespace between values: "\r\n" becomes "\n"
      out += static_cast<char>(c);
      continue;
    }
    if (escaped) {
      escaped = false;
      out += static_cast<char>(c);
    } else if (c == '\\') {
      escaped = true;
      out += '\\';
    } else if (c == '"') {
      in_string = false;
      out += '"';
    } else if (c < 0x20 || c == 0x7f) {
      escape(c);  // not valid JSON raw; kept harmless all the same
    } else if (c == 0xc2 && i + 1 < json.size() && static_cast<unsigned char>(json[i + 1]) >= 0x80 &&
               static_cast<unsigned char>(json[i + 1]) <= 0x9f) {
      escape(static_cast<unsigned char>(json[++i]));  // U+0080..U+009F in UTF-8
    } else {
      out += static_cast<char>(c);
    }
  }
  return out;
}

std::string checked_extracted_graph(std::string_view text, const std::string& source) {
  (void)parse_graph_structure(text, source);
  return without_terminal_controls(text);
}

}  // namespace fx
