// SPDX-License-Identifier: MIT
#include "fx/graph.h"

namespace fx {

const Node* Graph::find(std::string_view id) const {
  for (const auto& n : nodes)
    if (n.id == id) return &n;
  return nullptr;
}

Node* Graph::find(std::string_view id) {
  for (auto& n : nodes)
    if (n.id == id) return &n;
  return nullptr;
}

bool is_identifier_safe(std::string_view id) {
  if (id.empty() || id.size() > 64) return false;
  auto alpha = [](char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; };
  auto digit = [](char c) { return c >= '0' && c <= '9'; };
  if (!alpha(id[0])) return false;
  for (char c : id)
    if (!alpha(c) && !digit(c)) return false;
  return true;
}

}  // namespace fx
