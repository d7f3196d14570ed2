// SPDX-License-Identifier: MIT
#pragma once
// The prelude (nodes/core/*.glsl), node library code and the output node's functions, cut into
// their top-level declarations, so the emitter writes only those the target's entry point and
// the scheduled nodes reach. What a declaration needs is read from its code (the identifiers it
// uses), not declared by hand, so it cannot go stale (docs/node-format.md, "Prelude fragments").
#include <set>
#include <string>
#include <string_view>
#include <vector>

namespace fx::passes {

// One top-level declaration: a function, prototype, struct, constant or global variable, with
// the comment lines directly above it (no blank line between).
struct Declaration {
  int first_line = 0;  // 0-based line of the text where it starts (its comment included)
  int line_count = 0;
  bool blank_before = false;       // a blank line (or the start of the text) is right above it
  bool always = false;             // a preprocessor line, or code whose name could not be read: kept
  std::vector<std::string> names;  // what it declares
  std::set<std::string> uses;      // identifiers in its code, comments and .members excluded
};

// The declarations of `glsl` in order. Lines outside any (blank lines, comments followed by a
// blank line such as a file's header) belong to none.
std::vector<Declaration> split_declarations(std::string_view glsl);

// The lines of `text`, without their '\n' (no empty last line for a final newline).
std::vector<std::string_view> split_lines(std::string_view text);

// Adds the identifiers of `glsl` to `out`, comments and .members (swizzles, fields) excluded.
void collect_identifiers(std::string_view glsl, std::set<std::string>& out);

}  // namespace fx::passes
