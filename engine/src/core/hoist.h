// SPDX-License-Identifier: MIT
#pragma once
// Hoisted values (issue 12, docs/node-format.md "Hoisted values"): a node's instance text may end
// with a `//--- hoist` section of lines `TYPE NAME = EXPRESSION;`, values of the node's params
// alone (a rotation's matrix). The code generator computes each once per pixel, in fx_hoist()
// called first in the entry, into a global the instance body reads as $NAME: a CPU rasteriser
// does not move such work out of the march and fold loops by itself. Read by the node file's
// checks (node_library.cpp) and the emitter (codegen/emit.cpp).
#include <algorithm>
#include <cctype>
#include <string>
#include <string_view>
#include <vector>

namespace fx::hoist {

constexpr std::string_view kMarker = "//--- hoist";

struct Value {
  std::string type, name, glsl;  // glsl: the expression, placeholders not yet substituted
  int line = 0;                  // 0-based line of the value in the instance text
};

struct Split {
  std::string body;  // the instance body without the section
  std::vector<Value> values;
  std::vector<std::pair<int, std::string>> problems;  // 0-based line in the instance text, message
};

inline bool identifier(std::string_view s) {
  if (s.empty() || std::isdigit(static_cast<unsigned char>(s[0]))) return false;
  for (char c : s)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') return false;
  return true;
}

inline std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

// Cuts the `//--- hoist` section (a line of its own) off an instance text and reads its lines;
// blank lines and // comments are skipped.
inline Split split_instance(std::string_view instance) {
  Split out;
  size_t at = 0;
  int line = 0;
  while (at < instance.size()) {
    size_t end = instance.find('\n', at);
    if (end == std::string_view::npos) end = instance.size();
    if (trim(instance.substr(at, end - at)) == kMarker) break;
    at = end + 1;
    ++line;
  }
  out.body = std::string(instance.substr(0, std::min(at, instance.size())));
  if (at >= instance.size()) return out;
  at = instance.find('\n', at);
  while (at != std::string_view::npos && at < instance.size()) {
    ++line;
    size_t end = instance.find('\n', at + 1);
    std::string_view text =
        trim(instance.substr(at + 1, (end == std::string_view::npos ? instance.size() : end) - at - 1));
    at = end;
    if (text.empty() || text.starts_with("//")) continue;
    // TYPE NAME = EXPRESSION;
    const size_t space = text.find(' '), eq = text.find('=');
    Value v;
    v.line = line;
    if (space != std::string_view::npos && eq != std::string_view::npos && space < eq && text.ends_with(";")) {
      v.type = std::string(trim(text.substr(0, space)));
      v.name = std::string(trim(text.substr(space + 1, eq - space - 1)));
      v.glsl = std::string(trim(text.substr(eq + 1, text.size() - eq - 2)));
    }
    if (!identifier(v.type) || !identifier(v.name) || v.glsl.empty()) {
      out.problems.emplace_back(
          line, "a hoisted value is one line 'TYPE NAME = EXPRESSION;', not '" + std::string(text) + "'");
      continue;
    }
    out.values.push_back(std::move(v));
  }
  return out;
}

inline const Value* find(const std::vector<Value>& values, std::string_view name) {
  for (const Value& v : values)
    if (v.name == name) return &v;
  return nullptr;
}

// The global that holds an instance's hoisted value.
inline std::string global(const std::string& instance, const std::string& name) {
  return "nh_" + instance + "_" + name;
}

}  // namespace fx::hoist
