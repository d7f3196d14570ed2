#pragma once
// JSON helpers for reading node metadata and graph files.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "fx/node_library.h"
#include "fx/value.h"

namespace fx::json_util {

// The string member `key` of object j; records an error (prefixed by `where`) when absent.
std::string get_string(const nlohmann::json& j, const char* key, const std::string& where,
                       std::vector<std::string>& errors);

// The string member `key` of object j, "" when absent; records an error when it is not a string.
std::string optional_string(const nlohmann::json& j, const char* key, const std::string& where,
                            std::vector<std::string>& errors);

// A graph-file JSON value as a Value, without knowing its param (the shape decides).
// Returns nullopt and sets problem for null, objects, mixed arrays and non-finite numbers.
std::optional<Value> json_to_value(const nlohmann::json& j, std::string& problem);

// A JSON value checked against a param definition: type, component count, range, enum option.
std::optional<Value> value_for_param(const nlohmann::json& j, const ParamDef& param, std::string& problem);
// The same check for an already-decoded value.
bool check_value(const Value& v, const ParamDef& param, std::string& problem);

nlohmann::ordered_json value_to_json(const Value& v);

// "number", "array of 2 numbers", ... for messages.
std::string describe_json(const nlohmann::json& j);

}  // namespace fx::json_util
