// SPDX-License-Identifier: MIT
#pragma once
// Parameter values and their types.
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace fx {

enum class ParamType { Float, Int, Bool, Vec2, Vec3, Vec4, Color, Enum };

std::string_view param_type_name(ParamType t);
std::optional<ParamType> param_type_from_name(std::string_view name);
int component_count(ParamType t);  // 1 for scalars and enums, 2..4 for vectors, 3 for colour

// A parameter value as written in a graph file: a number, a bool, a vector, or an enum option.
// Ints are numbers with no fractional part.
using Value = std::variant<double, bool, std::vector<double>, std::string>;

// The value's components as numbers (bool -> 0/1; enum -> its index in options, -1 if unknown).
std::vector<double> value_components(const Value& v, const std::vector<std::string>& options = {});

}  // namespace fx
