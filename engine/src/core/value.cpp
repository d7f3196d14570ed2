// SPDX-License-Identifier: MIT
#include "fx/value.h"

#include <algorithm>
#include <array>

#include "name_table.h"

namespace fx {

namespace {
struct ParamTypeName {
  ParamType type;
  std::string_view name;
  int components;
};
constexpr std::array<ParamTypeName, 8> kParamTypes{{
    {ParamType::Float, "float", 1},
    {ParamType::Int, "int", 1},
    {ParamType::Bool, "bool", 1},
    {ParamType::Vec2, "vec2", 2},
    {ParamType::Vec3, "vec3", 3},
    {ParamType::Vec4, "vec4", 4},
    {ParamType::Color, "color", 3},
    {ParamType::Enum, "enum", 1},
}};
}  // namespace

std::string_view param_type_name(ParamType t) { return table_name(kParamTypes, t); }

std::optional<ParamType> param_type_from_name(std::string_view name) {
  return table_type<ParamType>(kParamTypes, name);
}

int component_count(ParamType t) {
  for (const auto& e : kParamTypes)
    if (e.type == t) return e.components;
  return 1;
}

std::vector<double> value_components(const Value& v, const std::vector<std::string>& options) {
  if (const auto* d = std::get_if<double>(&v)) return {*d};
  if (const auto* b = std::get_if<bool>(&v)) return {*b ? 1.0 : 0.0};
  if (const auto* vec = std::get_if<std::vector<double>>(&v)) return *vec;
  const auto& name = std::get<std::string>(v);
  auto it = std::find(options.begin(), options.end(), name);
  return {it == options.end() ? -1.0 : static_cast<double>(it - options.begin())};
}

}  // namespace fx
