// SPDX-License-Identifier: MIT
#include "json_util.h"

#include <cmath>

#include "text_util.h"

namespace fx::json_util {

using nlohmann::json;

std::string describe_json(const json& j) {
  switch (j.type()) {
    case json::value_t::null: return "null";
    case json::value_t::boolean: return "a bool";
    case json::value_t::string: return "a string";
    case json::value_t::array: return "an array of " + std::to_string(j.size());
    case json::value_t::object: return "an object";
    default: return "a number";
  }
}

std::optional<Value> json_to_value(const json& j, std::string& problem) {
  if (j.is_boolean()) return Value(j.get<bool>());
  if (j.is_string()) return Value(j.get<std::string>());
  if (j.is_number()) {
    double d = j.get<double>();
    if (!std::isfinite(d)) {
      problem = "is not a finite number";
      return std::nullopt;
    }
    return Value(d);
  }
  if (j.is_array()) {
    std::vector<double> v;
    for (const auto& e : j) {
      if (!e.is_number() || !std::isfinite(e.get<double>())) {
        problem = "must be an array of finite numbers";
        return std::nullopt;
      }
      v.push_back(e.get<double>());
    }
    return Value(std::move(v));
  }
  problem = "must be a number, bool, array of numbers or enum name, not " + describe_json(j);
  return std::nullopt;
}

namespace {
std::string expected_shape(const ParamDef& p) {
  switch (p.type) {
    case ParamType::Float: return "a number";
    case ParamType::Int: return "a whole number";
    case ParamType::Bool: return "true or false";
    case ParamType::Enum: return "one of " + join_choices(p.options);
    case ParamType::Color: return "an array of 3 numbers (r, g, b)";
    default: return "an array of " + std::to_string(component_count(p.type)) + " numbers";
  }
}

// What a decoded value is, for "expected X, not Y".
std::string describe_value(const Value& v) {
  if (const auto* d = std::get_if<double>(&v)) return "the number " + glsl_float(*d);
  if (const auto* b = std::get_if<bool>(&v)) return *b ? "true" : "false";
  if (const auto* s = std::get_if<std::string>(&v)) {
    return "the string \"" + shorten(*s, 40) + "\"";
  }
  return "an array of " + std::to_string(std::get<std::vector<double>>(v).size()) + " numbers";
}
}  // namespace

bool check_value(const Value& v, const ParamDef& p, std::string& problem, DiagnosticKind* kind) {
  auto set_kind = [&](DiagnosticKind k) {
    if (kind) *kind = k;
  };
  set_kind(DiagnosticKind::BadValue);
  auto wrong = [&]() {
    problem = "expected " + expected_shape(p) + ", not " + describe_value(v);
    return false;
  };
  switch (p.type) {
    case ParamType::Float:
    case ParamType::Int:
      if (!std::holds_alternative<double>(v)) return wrong();
      if (p.type == ParamType::Int) {
        const double d = std::get<double>(v);
        if (std::floor(d) != d) return wrong();
        // GLSL ints are 32-bit; a larger value would be cut (or undefined) on its way to the shader.
        if (d < -2147483648.0 || d > 2147483647.0) {
          set_kind(DiagnosticKind::Range);
          problem = glsl_float(d) + " does not fit a 32-bit int (GLSL int params hold -2147483648 to 2147483647)";
          return false;
        }
      }
      break;
    case ParamType::Bool:
      if (!std::holds_alternative<bool>(v)) return wrong();
      return true;
    case ParamType::Enum: {
      if (!std::holds_alternative<std::string>(v)) return wrong();
      const auto& name = std::get<std::string>(v);
      for (const auto& o : p.options)
        if (o == name) return true;
      std::string hint = nearest_name(name, p.options);
      problem = "'" + name + "' is not an option; expected " + join_choices(p.options) +
                (hint.empty() ? "" : " (did you mean '" + hint + "'?)");
      return false;
    }
    default:
      if (!std::holds_alternative<std::vector<double>>(v) ||
          std::get<std::vector<double>>(v).size() != static_cast<size_t>(component_count(p.type)))
        return wrong();
  }
  for (double c : value_components(v))
    if (!std::isfinite(c)) {  // files cannot hold one; an edit in memory can
      problem = glsl_float(c) + " is not a finite number";
      return false;
    }
  if (p.has_range) {
    for (double c : value_components(v)) {
      if (c < p.min || c > p.max) {
        set_kind(DiagnosticKind::Range);
        problem = glsl_float(c) + " is out of range [" + glsl_float(p.min) + ", " + glsl_float(p.max) + "]";
        return false;
      }
    }
  }
  return true;
}

std::optional<Value> value_for_param(const json& j, const ParamDef& param, std::string& problem, DiagnosticKind* kind) {
  auto v = json_to_value(j, problem);
  if (!v) {
    if (kind) *kind = DiagnosticKind::BadValue;
    return std::nullopt;
  }
  if (!check_value(*v, param, problem, kind)) return std::nullopt;
  return v;
}

nlohmann::ordered_json value_to_json(const Value& v) {
  auto number = [](double d) -> nlohmann::ordered_json {
    // Whole numbers print without a fraction so ints stay ints; the bytes stay stable.
    if (std::floor(d) == d && std::fabs(d) < 9.0e15) return static_cast<long long>(d);
    return d;
  };
  if (const auto* d = std::get_if<double>(&v)) return number(*d);
  if (const auto* b = std::get_if<bool>(&v)) return *b;
  if (const auto* s = std::get_if<std::string>(&v)) return *s;
  auto arr = nlohmann::ordered_json::array();
  for (double c : std::get<std::vector<double>>(v)) arr.push_back(number(c));
  return arr;
}

namespace {

using ojson = nlohmann::ordered_json;

std::string dump_scalar(const ojson& j) { return j.dump(-1, ' ', false, ojson::error_handler_t::replace); }

// The length of dump_flat(j), or something over `budget` as soon as it is clear that it does not
// fit: a huge nodes array is never written out flat only to be measured.
long flat_length(const ojson& j, long budget) {
  if (j.is_primitive()) return static_cast<long>(dump_scalar(j).size());
  long length = 2;
  for (auto it = j.begin(); it != j.end() && length <= budget; ++it) {
    if (it != j.begin()) length += 2;
    if (j.is_object()) length += static_cast<long>(dump_scalar(it.key()).size()) + 2;
    length += flat_length(*it, budget - length);
  }
  return length;
}

// One line, with a space after ',' and ':' (nlohmann's one-line form has none).
void dump_flat(const ojson& j, std::string& out) {
  if (j.is_primitive()) {
    out += dump_scalar(j);
    return;
  }
  out += j.is_object() ? '{' : '[';
  for (auto it = j.begin(); it != j.end(); ++it) {
    if (it != j.begin()) out += ", ";
    if (j.is_object()) out += dump_scalar(it.key()) + ": ";
    dump_flat(*it, out);
  }
  out += j.is_object() ? '}' : ']';
}

// `column`: where on its line this value starts. The top level always opens up, so each section
// of a graph file starts a line.
void dump_into(const ojson& j, int indent, int column, int width, bool top, std::string& out) {
  if (j.is_primitive() || j.empty() || (!top && column + flat_length(j, width) + 1 <= width)) {  // + 1: a comma
    dump_flat(j, out);
    return;
  }
  out += j.is_object() ? "{\n" : "[\n";
  for (auto it = j.begin(); it != j.end(); ++it) {
    if (it != j.begin()) out += ",\n";
    const size_t line_start = out.size();
    out += std::string(static_cast<size_t>(indent + 2), ' ');
    if (j.is_object()) out += dump_scalar(it.key()) + ": ";
    dump_into(*it, indent + 2, static_cast<int>(out.size() - line_start), width, false, out);
  }
  out += "\n" + std::string(static_cast<size_t>(indent), ' ') + (j.is_object() ? '}' : ']');
}

}  // namespace

std::string dump_readable(const nlohmann::ordered_json& j, int width) {
  std::string out;
  dump_into(j, 0, 0, width, true, out);
  return out;
}

}  // namespace fx::json_util
