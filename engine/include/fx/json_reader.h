// SPDX-License-Identifier: MIT
#pragma once
// The one way fxplorer reads JSON that comes from outside (graph files, node-file metadata, the
// clipboard, the graph embedded in an image): nesting is bounded while parsing, so nothing
// recursive that later walks, copies or prints a value can run off the stack.
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "fx/diagnostics.h"

namespace fx {

// Deepest nesting of arrays and objects accepted. Graph files nest 5 deep and node metadata 4;
// nlohmann's copy, comparison and dump recurse once per level, and 100 levels of that is a few
// kilobytes of stack.
inline constexpr int kMaxJsonDepth = 100;

// A number beyond double range (1e999) met by parse_json_bounded when it was asked to go on.
struct NonFiniteNumber {
  std::string pointer;  // JSON pointer of the number, e.g. "/nodes/0/params/radius"
  std::string token;    // as written, e.g. "1e999"
  int line = 0, column = 0;
};

// Where a value starts in the text (1-based; the column counts bytes, as in syntax errors).
struct JsonPosition {
  int line = 0, column = 0;
};
// Every value's position by its JSON pointer ("" is the root, "/params/2/min" a member).
using JsonPositions = std::unordered_map<std::string, JsonPosition>;

// How parse_json_bounded reports and recovers.
struct JsonReadOptions {
  // "invalid <what>: ..." in syntax-error messages, e.g. "metadata JSON".
  std::string what = "JSON";
  // When set, numbers beyond double range are read as null and recorded here (up to 16; the
  // next one is an error), so that the caller can report every problem of a file at once.
  // When null, the first such number is an error.
  std::vector<NonFiniteNumber>* non_finite = nullptr;
  // When set, receives the position of every value of a text that parsed, so that a reader's
  // later problems ("min" is not a number) name the line and column of what they are about.
  JsonPositions* positions = nullptr;
};

// The position recorded for `pointer`, or for its nearest recorded ancestor (a missing member is
// reported at the object that lacks it); {0, 0} when none.
JsonPosition position_of(const JsonPositions& positions, std::string_view pointer);

// Parses `text` as one JSON value. Nesting deeper than kMaxJsonDepth is refused as soon as the
// parser reaches it, before the tree below is built. Throws InputError with one diagnostic
// naming `source_name`, the line and column, and (for too deep nesting) the JSON pointer.
nlohmann::json parse_json_bounded(std::string_view text, const std::string& source_name,
                                  const JsonReadOptions& options = {});

}  // namespace fx
