// SPDX-License-Identifier: MIT
#pragma once
// JSON helpers for reading node metadata and graph files.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "fx/diagnostics.h"
#include "fx/node_library.h"
#include "fx/value.h"

namespace fx::json_util {

// A graph-file JSON value as a Value, without knowing its param (the shape decides).
// Returns nullopt and sets problem for null, objects, mixed arrays and non-finite numbers.
std::optional<Value> json_to_value(const nlohmann::json& j, std::string& problem);

// A JSON value checked against a param definition: type, component count, range, enum option.
std::optional<Value> value_for_param(const nlohmann::json& j, const ParamDef& param, std::string& problem,
                                     DiagnosticKind* kind = nullptr);
// The same check for an already-decoded value. `kind`, when given, says which: Range for a value
// outside the param's range (or a 32-bit int), BadValue for anything else.
bool check_value(const Value& v, const ParamDef& param, std::string& problem, DiagnosticKind* kind = nullptr);

nlohmann::ordered_json value_to_json(const Value& v);

// JSON as people read and diff it: two-space indents, but an object or array that fits on one
// line within `width` columns (indent included) stays on that line, so a node or a vec3 is one
// line and a saved file keeps the shape of the hand-written examples. Deterministic; invalid
// UTF-8 in strings is written as U+FFFD. Ends without a newline.
std::string dump_readable(const nlohmann::ordered_json& j, int width = 120);

// "number", "array of 2 numbers", ... for messages.
std::string describe_json(const nlohmann::json& j);

}  // namespace fx::json_util
