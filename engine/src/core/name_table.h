// SPDX-License-Identifier: MIT
#pragma once
// Lookups in the small constexpr tables that pair an enum with its file-format name (port types,
// param types): one implementation for both directions.
#include <optional>
#include <string_view>

namespace fx {

// Each entry of `table` has `type` (the enum) and `name`; "?" for a value not in the table.
template <class Table, class Enum>
std::string_view table_name(const Table& table, Enum type) {
  for (const auto& e : table)
    if (e.type == type) return e.name;
  return "?";
}

template <class Enum, class Table>
std::optional<Enum> table_type(const Table& table, std::string_view name) {
  for (const auto& e : table)
    if (e.name == name) return e.type;
  return std::nullopt;
}

}  // namespace fx
