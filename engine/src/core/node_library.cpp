// SPDX-License-Identifier: MIT
#include "fx/node_library.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <sstream>

#include "embedded_nodes.h"
#include "fx/folder_scan.h"
#include "fx/graph.h"
#include "fx/json_reader.h"
#include "hoist.h"
#include "json_util.h"
#include "name_table.h"
#include "node_metadata.h"
#include "text_util.h"

namespace fx {

namespace {

using nlohmann::json;

constexpr std::string_view kMetadataOpen = "/* fxnode";
constexpr std::string_view kMetadataClose = "*/";
constexpr std::string_view kInstanceMarker = "//--- instance";

struct PortTypeName {
  PortType type;
  std::string_view name;
};
constexpr std::array<PortTypeName, 8> kPortTypes{{
    {PortType::Sdf, "sdf"},
    {PortType::Fold, "fold"},
    {PortType::Color, "color"},
    {PortType::Light, "light"},
    {PortType::Effect, "effect"},
    {PortType::Float, "float"},
    {PortType::Vec3, "vec3"},
    {PortType::None, "none"},
}};

// The port types an input may have (every one but none), for "did you mean".
std::vector<std::string> input_type_names() {
  std::vector<std::string> names;
  for (const auto& e : kPortTypes)
    if (e.type != PortType::None) names.emplace_back(e.name);
  return names;
}

int line_of_offset(std::string_view text, size_t offset) {
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + std::min(offset, text.size()), '\n'));
}

size_t skip_blank(std::string_view text, size_t pos = 0) {
  while (pos < text.size() && (text[pos] == ' ' || text[pos] == '\t' || text[pos] == '\n' || text[pos] == '\r')) ++pos;
  return pos;
}

// " (did you mean 'x'?)" when `name` is a plausible typo of one of `names`.
std::string did_you_mean(std::string_view name, const std::vector<std::string>& names) {
  const std::string hint = nearest_name(name, names);
  return hint.empty() ? "" : " (did you mean '" + hint + "'?)";
}

std::vector<std::string> param_names(const NodeDef& def) {
  std::vector<std::string> names;
  for (const auto& p : def.params) names.push_back(p.name);
  return names;
}

std::vector<std::string> input_names(const NodeDef& def) {
  std::vector<std::string> names;
  for (const auto& p : def.inputs) names.push_back(p.name);
  return names;
}

// Checks that every $param, @input( and @input.bound placeholder in GLSL names something the
// node declares. A bound expression has no point to call an input at: only @input.bound.
// `hoisted`: the instance's hoisted values, which its body reads as $name; `hoisted_expression`:
// the text is one of them (params only).
void check_placeholders(const NodeDef& def, std::string_view glsl, int first_line, std::vector<Diagnostic>& problems,
                        bool bound_expression = false, const std::vector<hoist::Value>* hoisted = nullptr,
                        bool hoisted_expression = false) {
  for (size_t i = 0; i < glsl.size(); ++i) {
    char sigil = glsl[i];
    if (sigil != '$' && sigil != '@') continue;
    size_t j = i + 1;
    while (j < glsl.size() && (std::isalnum(static_cast<unsigned char>(glsl[j])) || glsl[j] == '_')) ++j;
    std::string name(glsl.substr(i + 1, j - i - 1));
    int line = first_line + line_of_offset(glsl, i) - 1;
    if (sigil == '$' && hoisted && hoist::find(*hoisted, name)) {
      // a hoisted value: computed before the march (codegen's fx_hoist)
    } else if (hoisted_expression && sigil == '@') {
      problems.push_back({def.source_path, line, 0, "", "",
                          "'@" + name + "' in a hoisted value: it may depend on params only",
                          DiagnosticKind::NodeFile});
    } else if (sigil == '$' && !def.find_param(name)) {
      problems.push_back(
          {def.source_path, line, 0, "", "",
           "'$" + name + "' is not a param of node type '" + def.name + "'" + did_you_mean(name, param_names(def)),
           DiagnosticKind::NodeFile});
    } else if (sigil == '@' && !def.find_input(name)) {
      problems.push_back(
          {def.source_path, line, 0, "", "",
           "'@" + name + "' is not an input of node type '" + def.name + "'" + did_you_mean(name, input_names(def)),
           DiagnosticKind::NodeFile});
    } else if (sigil == '@' && glsl.substr(j).starts_with(".bound")) {
      // The input's scene bound (codegen/bounds.cpp), or a fold chain's (nodes/core/folds.glsl).
      const PortType type = def.find_input(name)->type;
      if (type != PortType::Sdf && type != PortType::Fold)
        problems.push_back({def.source_path, line, 0, "", "",
                            "'@" + name + ".bound': only sdf and fold inputs have a bound", DiagnosticKind::NodeFile});
      j += 6;
    } else if (sigil == '@' && (bound_expression || j >= glsl.size() || glsl[j] != '(')) {
      problems.push_back({def.source_path, line, 0, "", "",
                          bound_expression ? "'@" + name + "' in a bound: write @" + name + ".bound"
                                           : "'@" + name + "' must be called like a function: @" + name + "(...)",
                          DiagnosticKind::NodeFile});
    }
    i = j - 1;
  }
}

// An int param's values become GLSL ints, which are 32-bit.
bool fits_glsl_int(double v) { return v >= -2147483648.0 && v <= 2147483647.0; }

// The problems of a metadata block, each at the file line and column of the value its JSON
// pointer names (or of the nearest enclosing value, for a member that is missing), so a bad
// "min" is reported where it stands, the way the graph reader reports positions.
class MetadataProblems {
 public:
  // `first_line`/`first_column`: where the metadata JSON text starts in the node file.
  MetadataProblems(const std::string& path, const JsonPositions& positions, int first_line, int first_column)
      : path_(path), positions_(&positions), first_line_(first_line), first_column_(first_column) {}
  // Metadata inside another file (a code node's object in a graph): each problem goes to `sink`.
  explicit MetadataProblems(MetadataSink sink) : sink_(std::move(sink)) {}

  void add(const std::string& pointer, std::string message) {
    if (sink_) {
      sink_(pointer, message);
      items_.push_back({path_, 0, 0, "", pointer, std::move(message), DiagnosticKind::NodeFile});
      return;
    }
    const JsonPosition at = position_of(*positions_, pointer);
    const int line = at.line > 0 ? first_line_ + at.line - 1 : first_line_;
    const int column = at.line == 1 ? first_column_ + at.column - 1 : at.column;
    items_.push_back({path_, line, column, "", pointer, std::move(message), DiagnosticKind::NodeFile});
  }
  // Reports every member of `object` not in `known`, with the nearest known name as a hint.
  void unknown_fields(const json& object, const std::string& pointer, const std::vector<std::string>& known) {
    for (const auto& [key, _] : object.items())
      if (std::find(known.begin(), known.end(), key) == known.end())
        add(pointer + "/" + key,
            "unknown field '" + key + "'" + did_you_mean(key, known) + "; expected " + join_choices(known));
  }
  // The string member `key` of `object` at `pointer`; "" and a problem when absent (if
  // `required`) or not a string.
  std::string string(const json& object, const char* key, const std::string& pointer, bool required = true) {
    if (!object.contains(key)) {
      if (required) add(pointer, std::string("missing \"") + key + "\"");
      return "";
    }
    if (!object[key].is_string()) {
      add(pointer + "/" + key,
          std::string("\"") + key + "\" must be a string, not " + json_util::describe_json(object[key]));
      return "";
    }
    return object[key].get<std::string>();
  }
  bool empty() const { return items_.empty(); }
  std::vector<Diagnostic>& items() { return items_; }

 private:
  std::string path_;
  const JsonPositions* positions_ = nullptr;
  int first_line_ = 1, first_column_ = 1;
  MetadataSink sink_;
  std::vector<Diagnostic> items_;
};

// Reads one param of the metadata block at `at` ("/params/2"), checking its default against its
// own type and range.
ParamDef parse_param(const json& j, const std::string& at, MetadataProblems& problems) {
  static const std::vector<std::string> kKeys{"name",     "type",     "doc",   "default", "min",  "max",
                                              "soft_min", "soft_max", "scale", "options", "loop", "fast_values"};
  problems.unknown_fields(j, at, kKeys);
  ParamDef p;
  p.name = problems.string(j, "name", at);
  std::string type = problems.string(j, "type", at);
  if (auto t = param_type_from_name(type)) {
    p.type = *t;
  } else if (!type.empty()) {
    static const std::vector<std::string> kTypes{"float", "int", "bool", "vec2", "vec3", "vec4", "color", "enum"};
    problems.add(at + "/type", "unknown param type '" + type + "'" + did_you_mean(type, kTypes) + " (expected " +
                                   join_choices(kTypes) + ")");
  }
  p.doc = problems.string(j, "doc", at, false);
  if (p.type == ParamType::Enum) {
    if (!j.contains("options") || !j["options"].is_array() || j["options"].empty()) {
      problems.add(j.contains("options") ? at + "/options" : at,
                   "enum param '" + p.name + "' needs a non-empty \"options\" array");
    } else {
      for (size_t k = 0; k < j["options"].size(); ++k) {
        const json& o = j["options"][k];
        if (!o.is_string())
          problems.add(at + "/options/" + std::to_string(k),
                       "enum param '" + p.name + "': options must be strings, not " + json_util::describe_json(o));
        p.options.push_back(o.is_string() ? o.get<std::string>() : "?");
      }
    }
  }
  // A pair of bounds: both present and numbers; the problem points at the first one that is not.
  auto bounds = [&](const char* low, const char* high, double& low_value, double& high_value) {
    for (const char* key : {low, high})
      if (!j.contains(key) || !j[key].is_number()) {
        problems.add(
            j.contains(key) ? at + "/" + key : at,
            "param '" + p.name + "' needs both \"" + low + "\" and \"" + high + "\" as numbers" +
                (j.contains(key) ? std::string(", not ") + json_util::describe_json(j[key]) + " as \"" + key + "\""
                                 : ""));
        return false;
      }
    low_value = j[low].get<double>();
    high_value = j[high].get<double>();
    return true;
  };
  if (j.contains("min") || j.contains("max")) {
    if (bounds("min", "max", p.min, p.max)) {
      p.has_range = true;
      if (p.type == ParamType::Int && (!fits_glsl_int(p.min) || !fits_glsl_int(p.max)))
        problems.add(at + (fits_glsl_int(p.min) ? "/max" : "/min"),
                     "int param '" + p.name + "' has a range beyond a 32-bit GLSL int");
    }
  }
  if (j.contains("soft_min") || j.contains("soft_max")) {
    if (bounds("soft_min", "soft_max", p.soft_min, p.soft_max)) {
      p.has_soft_range = true;
      if (!(p.soft_min < p.soft_max) || (p.has_range && (p.soft_min < p.min || p.soft_max > p.max)))
        problems.add(at + "/soft_min", "param '" + p.name + "': soft_min < soft_max must lie within min and max");
    }
  }
  if (j.contains("scale")) {
    const std::string scale = j["scale"].is_string() ? j["scale"].get<std::string>() : "";
    if (scale == "log") p.logarithmic = true;
    else if (scale != "linear")
      problems.add(at + "/scale", "param '" + p.name + "': \"scale\" is \"linear\" or \"log\"");
  }
  if (j.contains("loop")) {
    if (!j["loop"].is_boolean())
      problems.add(at + "/loop", "param '" + p.name + "': \"loop\" must be true or false, not " +
                                     json_util::describe_json(j["loop"]));
    else if (j["loop"].get<bool>() && p.type != ParamType::Int)
      problems.add(at + "/loop", "param '" + p.name + "': \"loop\" marks an int param (a loop count)");
    else p.loop = j["loop"].get<bool>();
  }
  if (j.contains("fast_values")) {
    const json& fast = j["fast_values"];
    const bool vector = p.type == ParamType::Vec2 || p.type == ParamType::Vec3 || p.type == ParamType::Vec4;
    const size_t n = static_cast<size_t>(component_count(p.type));
    const std::string what = vector                      ? "an array of " + std::to_string(n) + " numbers"
                             : p.type == ParamType::Bool ? "true or false"
                                                         : "a number of its type";
    // One value: its components (a scalar's one number, a vector's array), each within the range.
    auto components = [&](const json& v) -> std::optional<std::vector<double>> {
      std::vector<double> out;
      if (p.type == ParamType::Bool) {
        if (!v.is_boolean()) return std::nullopt;
        return std::vector<double>{v.get<bool>() ? 1.0 : 0.0};  // value_components' form
      }
      for (const json& c : vector ? v : json::array({v})) {
        if (!c.is_number()) return std::nullopt;
        const double x = c.get<double>();
        if ((p.has_range && (x < p.min || x > p.max)) ||
            (p.type == ParamType::Int && (std::trunc(x) != x || std::abs(x) > 2147483647.0)))
          return std::nullopt;
        out.push_back(x);
      }
      if (vector && (!v.is_array() || out.size() != n)) return std::nullopt;
      return out;
    };
    if (p.type != ParamType::Float && p.type != ParamType::Int && p.type != ParamType::Bool && !vector)
      problems.add(at + "/fast_values",
                   "param '" + p.name + "': \"fast_values\" marks a float, int, bool or vector param");
    else if (!fast.is_array() || fast.empty() || fast.size() > 8)
      problems.add(at + "/fast_values", "param '" + p.name + "': \"fast_values\" is an array of 1 to 8 values, not " +
                                            json_util::describe_json(fast));
    else
      for (size_t k = 0; k < fast.size(); ++k) {
        auto value = components(fast[k]);
        if (!value) {
          problems.add(at + "/fast_values/" + std::to_string(k), "param '" + p.name + "': a fast value is " + what +
                                                                     " within its range, not " +
                                                                     json_util::describe_json(fast[k]));
          p.fast_values.clear();
          break;
        }
        p.fast_values.push_back(std::move(*value));
      }
  }
  if (!j.contains("default")) {
    problems.add(at, "param '" + p.name + "' has no \"default\"");
    return p;
  }
  std::string problem;
  if (auto v = json_util::value_for_param(j["default"], p, problem)) {
    p.default_value = *v;
  } else {
    problems.add(at + "/default", "default of param '" + p.name + "': " + problem);
  }
  return p;
}

// Reads one input of the metadata block at `at` ("/inputs/0").
PortDef parse_input(const json& j, const std::string& at, MetadataProblems& problems) {
  static const std::vector<std::string> kKeys{"name", "type", "optional", "default", "doc"};
  problems.unknown_fields(j, at, kKeys);
  PortDef port;
  port.name = problems.string(j, "name", at);
  std::string type = problems.string(j, "type", at);
  auto t = port_type_from_name(type);
  if (!t || *t == PortType::None) {
    if (j.contains("type") && j["type"].is_string())
      problems.add(at + "/type", "input '" + port.name + "' has unknown type '" + type + "'" +
                                     did_you_mean(type, input_type_names()));
  } else {
    port.type = *t;
  }
  if (j.contains("optional")) {
    if (j["optional"].is_boolean()) port.optional = j["optional"].get<bool>();
    else
      problems.add(at + "/optional",
                   "\"optional\" must be true or false, not " + json_util::describe_json(j["optional"]));
  }
  port.default_function = problems.string(j, "default", at, false);
  if (!port.default_function.empty() && !is_identifier_safe(port.default_function))
    problems.add(at + "/default", "input '" + port.name + "' default must name a GLSL function");
  port.doc = problems.string(j, "doc", at, false);
  return port;
}

// "inputs" and "params" of a metadata block: each entry an object, names identifier-safe and
// unique across both (a link can target either).
void read_ports_and_params(const json& meta, NodeDef& def, MetadataProblems& problems) {
  std::set<std::string> names;
  auto claim = [&](const std::string& name, const char* what, const std::string& at) {
    if (!is_identifier_safe(name))
      problems.add(at + "/name", std::string(what) + " name '" + name + "' is not identifier-safe");
    if (!names.insert(name).second)
      problems.add(at + "/name", "'" + name + "' is declared twice (inputs and params share one namespace)");
  };
  // Each entry of "inputs" and "params" must be an object; anything else is reported and left out.
  auto entries = [&](const char* key, auto read_one) {
    if (!meta.contains(key)) return;
    const json& list = meta[key];
    const std::string list_at = std::string("/") + key;
    if (!list.is_array()) {
      problems.add(list_at, std::string("\"") + key + "\" must be an array, not " + json_util::describe_json(list));
      return;
    }
    for (size_t i = 0; i < list.size(); ++i) {
      const std::string at = list_at + "/" + std::to_string(i);
      if (!list[i].is_object())
        problems.add(at, "must be an object with \"name\" and \"type\", not " + json_util::describe_json(list[i]));
      else read_one(list[i], at);
    }
  };
  entries("inputs", [&](const json& j, const std::string& at) {
    PortDef port = parse_input(j, at, problems);
    claim(port.name, "input", at);
    def.inputs.push_back(std::move(port));
  });
  entries("params", [&](const json& j, const std::string& at) {
    ParamDef p = parse_param(j, at, problems);
    claim(p.name, "param", at);
    def.params.push_back(std::move(p));
  });
}

}  // namespace

void read_metadata_ports_and_params(const json& meta, NodeDef& def, const MetadataSink& sink) {
  MetadataProblems problems(sink);
  read_ports_and_params(meta, def, problems);
}

std::vector<Diagnostic> placeholder_problems(const NodeDef& def, std::string_view glsl, int first_line,
                                             bool bound_expression) {
  std::vector<Diagnostic> problems;
  check_placeholders(def, glsl, first_line, problems, bound_expression);
  return problems;
}

std::string_view port_type_name(PortType t) { return table_name(kPortTypes, t); }

std::optional<PortType> port_type_from_name(std::string_view name) { return table_type<PortType>(kPortTypes, name); }

const PortDef* NodeDef::find_input(std::string_view port) const {
  for (const auto& p : inputs)
    if (p.name == port) return &p;
  return nullptr;
}

const ParamDef* NodeDef::find_param(std::string_view param) const {
  for (const auto& p : params)
    if (p.name == param) return &p;
  return nullptr;
}

bool is_node_file(std::string_view text) { return text.substr(skip_blank(text)).starts_with(kMetadataOpen); }

NodeDef parse_node_file(std::string_view text, const std::string& path) {
  auto fail = [&](int line, std::string message) {
    throw InputError({{path, line, 0, "", "", std::move(message), DiagnosticKind::NodeFile}});
  };
  size_t open = skip_blank(text);
  if (!text.substr(open).starts_with(kMetadataOpen))
    fail(1, "a node file must start with a '/* fxnode { ... } */' metadata block");
  size_t json_begin = open + kMetadataOpen.size();
  size_t close = text.find(kMetadataClose, json_begin);
  if (close == std::string_view::npos) fail(line_of_offset(text, open), "metadata block is not closed with '*/'");

  // Positions in the metadata text become positions in the file: its first line starts at the
  // column after "/* fxnode".
  const int json_line = line_of_offset(text, json_begin);
  const size_t line_start = text.rfind('\n', json_begin == 0 ? 0 : json_begin - 1);
  const int json_column =
      static_cast<int>(json_begin - (line_start == std::string_view::npos ? 0 : line_start + 1)) + 1;
  std::string_view meta_text = text.substr(json_begin, close - json_begin);
  json meta;
  JsonPositions positions;
  try {
    meta = parse_json_bounded(meta_text, path, {"metadata JSON", nullptr, &positions});
  } catch (const InputError& e) {
    Diagnostic d = e.diagnostics().front();
    const int line = std::max(d.line, 1);
    d.column = line == 1 && d.column > 0 ? json_column + d.column - 1 : d.column;
    d.line = json_line + line - 1;
    throw InputError({d});
  }
  MetadataProblems problems(path, positions, json_line, json_column);
  if (!meta.is_object()) {
    problems.add("", "metadata must be a JSON object, not " + json_util::describe_json(meta));
    throw InputError(std::move(problems.items()));
  }

  NodeDef def;
  def.source_path = path;
  def.name = problems.string(meta, "name", "");
  def.category = problems.string(meta, "category", "");
  def.doc = problems.string(meta, "doc", "");
  std::string output = problems.string(meta, "output", "");
  if (auto t = port_type_from_name(output)) {
    def.output = *t;
  } else if (!output.empty()) {
    std::vector<std::string> outputs = input_type_names();
    outputs.emplace_back("none");
    problems.add("/output", "unknown output type '" + output + "'" + did_you_mean(output, outputs) + " (expected " +
                                join_choices(outputs) + ")");
  }
  if (!def.name.empty() && !is_identifier_safe(def.name))
    problems.add("/name", "node name '" + def.name + "' is not identifier-safe");
  problems.unknown_fields(meta, "", {"name", "category", "doc", "output", "inputs", "params", "bound"});

  read_ports_and_params(meta, def, problems);
  def.bound_glsl = problems.string(meta, "bound", "", false);
  // A fold step's bound is what `iterate` can say about the chain ending at it (nodes/core/folds.glsl).
  if (!def.bound_glsl.empty() && def.output != PortType::Sdf && def.output != PortType::Fold)
    problems.add("/bound", "\"bound\" belongs to sdf and fold nodes only");
  if (!problems.empty()) throw InputError(std::move(problems.items()));

  size_t code_begin = close + kMetadataClose.size();
  size_t marker = text.find(kInstanceMarker, code_begin);
  if (marker == std::string_view::npos)
    fail(line_of_offset(text, close), "missing the '//--- instance' line that starts the instance body");
  def.library_glsl = std::string(text.substr(code_begin, marker - code_begin));
  def.library_line = line_of_offset(text, code_begin);
  size_t body_begin = text.find('\n', marker);
  body_begin = body_begin == std::string_view::npos ? text.size() : body_begin + 1;
  def.instance_glsl = std::string(text.substr(body_begin));
  def.instance_line = line_of_offset(text, body_begin);

  std::vector<Diagnostic> code_problems;
  const hoist::Split hoisted = hoist::split_instance(def.instance_glsl);
  check_placeholders(def, hoisted.body, def.instance_line, code_problems, false, &hoisted.values);
  for (const auto& [line, message] : hoisted.problems)
    code_problems.push_back({path, def.instance_line + line, 0, "", "", message, DiagnosticKind::NodeFile});
  for (const hoist::Value& v : hoisted.values) {
    if (def.find_param(v.name) || def.find_input(v.name) || &v != hoist::find(hoisted.values, v.name))
      code_problems.push_back(
          {path, def.instance_line + v.line, 0, "", "",
           "'" + v.name + "' is declared twice (inputs, params and hoisted values share one namespace)",
           DiagnosticKind::NodeFile});
    check_placeholders(def, v.glsl, def.instance_line + v.line, code_problems, false, nullptr, true);
  }
  // The bound is one JSON string: its placeholders are reported at the line it stands on.
  const JsonPosition bound_at = position_of(positions, "/bound");
  check_placeholders(def, def.bound_glsl, bound_at.line > 0 ? json_line + bound_at.line - 1 : json_line, code_problems,
                     true);
  for (size_t i = 0; i < def.library_glsl.size(); ++i)
    if (def.library_glsl[i] == '$' || def.library_glsl[i] == '@')
      code_problems.push_back({path, def.library_line + line_of_offset(def.library_glsl, i) - 1, 0, "", "",
                               "placeholders ($param, @input) belong in the instance body, not the library code",
                               DiagnosticKind::NodeFile});
  if (!code_problems.empty()) throw InputError(std::move(code_problems));
  return def;
}

void NodeLibrary::add_file(std::string_view text, const std::string& path, bool is_prelude_fragment,
                           std::vector<Diagnostic>& problems) {
  if (is_prelude_fragment) {
    prelude_ += "// ---- " + path + "\n";
    prelude_ += text;
    if (!prelude_.ends_with('\n')) prelude_ += '\n';
    prelude_fragments_.push_back({path, std::string(text)});
    return;
  }
  try {
    add(parse_node_file(text, path));
  } catch (const InputError& e) {
    problems.insert(problems.end(), e.diagnostics().begin(), e.diagnostics().end());
  } catch (const std::exception& e) {
    // Not expected (every field is checked), but one bad file must never stop the library loading.
    problems.push_back(
        {path, 0, 0, "", "", std::string("cannot read the node file: ") + e.what(), DiagnosticKind::NodeFile});
  }
}

NodeLibrary NodeLibrary::builtin() {
  NodeLibrary lib;
  // prelude.glsl first: the other fragments and every node build on its types.
  for (const auto& f : embedded_node_files())
    if (f.path == "core/prelude.glsl") lib.add_file(f.content, "nodes/" + std::string(f.path), true, lib.problems_);
  std::vector<std::pair<std::string, std::string>> groups;
  for (const auto& f : embedded_node_files()) {
    if (f.path == "core/prelude.glsl") continue;
    if (f.path.ends_with(".json")) {
      groups.emplace_back("nodes/" + std::string(f.path), std::string(f.content));
      continue;
    }
    bool fragment = !is_node_file(f.content);
    lib.add_file(f.content, "nodes/" + std::string(f.path), fragment, lib.problems_);
  }
  lib.add_group_files(groups, lib.problems_);
  return lib;
}

void NodeLibrary::add_directory(const std::filesystem::path& dir, std::vector<Diagnostic>& problems) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    problems.push_back(
        {dir.string(), 0, 0, "", "", "node folder does not exist or is not a folder; skipped", DiagnosticKind::Io});
    return;
  }
  // Never throws, and a part it cannot read (a link to itself, a folder without permission) is
  // one warning while the rest still loads (fx/folder_scan.h).
  FolderScan scan = scan_folder(dir, {".glsl", ".json"});
  problems.insert(problems.end(), scan.problems.begin(), scan.problems.end());
  std::vector<fs::path> files = std::move(scan.files);
  // A prelude.glsl first, as builtin() does: the other fragments (core/folds.glsl) build on it.
  std::sort(files.begin(), files.end(), [](const fs::path& a, const fs::path& b) {
    const bool pa = a.filename() == "prelude.glsl", pb = b.filename() == "prelude.glsl";
    return pa != pb ? pa : a < b;
  });
  std::vector<std::pair<std::string, std::string>> groups;
  for (const auto& path : files) {
    const std::uintmax_t size = fs::file_size(path, ec);
    if (!ec && size > kMaxNodeFileBytes) {
      problems.push_back({path.string(), 0, 0, "", "",
                          "node file is " + std::to_string(size) + " bytes; node files are limited to " +
                              std::to_string(kMaxNodeFileBytes / 1024) + " KiB",
                          DiagnosticKind::NodeFile});
      continue;
    }
    std::ifstream in(path, std::ios::binary);
    std::stringstream buffer;
    buffer << in.rdbuf();
    if (!in && !in.eof()) {
      problems.push_back({path.string(), 0, 0, "", "", "cannot read this node file; skipped", DiagnosticKind::Io});
      continue;
    }
    std::string text = buffer.str();
    if (path.extension() == ".json") groups.emplace_back(path.string(), std::move(text));
    else add_file(text, path.string(), !is_node_file(text), problems);
  }
  add_group_files(groups, problems);
}

void NodeLibrary::add(NodeDef def) {
  std::string name = def.name;
  defs_.insert_or_assign(std::move(name), std::move(def));
}

const NodeDef* NodeLibrary::find(std::string_view name) const {
  auto it = defs_.find(name);
  return it == defs_.end() ? nullptr : &it->second;
}

std::vector<const NodeDef*> NodeLibrary::all() const {
  std::vector<const NodeDef*> out;
  for (const auto& [_, def] : defs_) out.push_back(&def);
  std::stable_sort(out.begin(), out.end(),
                   [](const NodeDef* a, const NodeDef* b) { return a->category < b->category; });
  return out;
}

std::string NodeLibrary::nearest(std::string_view name) const {
  std::vector<std::string> names;
  for (const auto& [n, _] : defs_) names.push_back(n);
  return nearest_name(name, names);
}

}  // namespace fx
