// SPDX-License-Identifier: MIT
// Code nodes: the definition a graph carries for a node of type "code" (fx/code_node.h), read,
// written and checked (code_node_io.h: one hook each in the graph reader, writer and
// validation), and the add menu's default bodies. docs/graph-format.md, "Code nodes".
#include <algorithm>
#include <set>
#include <tuple>

#include "code_node_io.h"
#include "codegen/code_guard.h"
#include "fx/group.h"
#include "json_util.h"
#include "node_metadata.h"
#include "text_util.h"

namespace fx {

using nlohmann::json;
using ojson = nlohmann::ordered_json;

namespace {

// A code node may be any node but an output node: its function is called by the nodes it feeds.
std::vector<std::string> code_output_names() {
  std::vector<std::string> names;
  for (PortType t : {PortType::Sdf, PortType::Fold, PortType::Color, PortType::Light, PortType::Effect, PortType::Float,
                     PortType::Vec3})
    names.emplace_back(port_type_name(t));
  return names;
}

NodeDef code_def_base() {
  NodeDef def;
  def.name = kCodeNodeType;
  def.category = kCodeNodeType;
  // Lines of the body are counted from 1; the emitter marks them as a code body (LineOrigin), so
  // a glslang error reads "(code) body line N".
  def.instance_line = 1;
  return def;
}

ParamDef float_param(std::string name, double value, double min, double max, std::string doc) {
  ParamDef p;
  p.name = std::move(name);
  p.type = ParamType::Float;
  p.default_value = value;
  p.min = min;
  p.max = max;
  p.has_range = true;
  p.doc = std::move(doc);
  return p;
}

}  // namespace

const NodeDef* definition_of(const Node& node, const NodeLibrary& library) {
  return node.code ? node.code.get() : library.find(node.type);
}

bool has_code_node(const Graph& graph) {
  for (const Node& n : graph.nodes)
    if (n.code || (n.group && has_code_node(n.group->graph))) return true;
  return false;
}

std::shared_ptr<const NodeDef> make_code_def(PortType output, std::string body, std::vector<ParamDef> params,
                                             std::vector<PortDef> inputs, std::string doc) {
  NodeDef def = code_def_base();
  def.output = output;
  def.instance_glsl = std::move(body);
  def.params = std::move(params);
  def.inputs = std::move(inputs);
  def.doc = std::move(doc);
  return std::make_shared<const NodeDef>(std::move(def));
}

std::shared_ptr<const NodeDef> with_code_body(const NodeDef& def, std::string body) {
  NodeDef copy = def;
  copy.instance_glsl = std::move(body);
  return std::make_shared<const NodeDef>(std::move(copy));
}

std::shared_ptr<const NodeDef> default_code_def(PortType output) {
  switch (output) {
    case PortType::Fold:
      return make_code_def(PortType::Fold, "@prev(s);\ns.z = clamp(s.z, -$limit, $limit) * 2.0 - s.z;\n",
                           {float_param("limit", 1.0, 0.01, 4.0, "Folding limit.")},
                           {PortDef{"prev", PortType::Fold, true, "", "The step that runs before this one."}},
                           "A box fold, as code.");
    case PortType::Color:
      return make_code_def(PortType::Color, "return mix(vec3(0.5), s.n * 0.5 + 0.5, $amount);\n",
                           {float_param("amount", 1.0, 0.0, 1.0, "How much of the normal shows.")}, {},
                           "The surface normal as a colour, as code.");
    default:
      return make_code_def(PortType::Sdf, "return Sdf(length(p) - $radius, fx_trap_update(fx_trap_init(), p));\n",
                           {float_param("radius", 1.0, 0.001, 100.0, "Radius.")}, {}, "A sphere, as code.");
  }
}

std::shared_ptr<const NodeDef> read_code(const json& j, const std::string& at,
                                         const std::function<void(const std::string&, const std::string&)>& error) {
  NodeDef def = code_def_base();
  if (!j.is_object()) {
    error(at, "\"code\" must be an object {\"output\", \"inputs\", \"params\", \"body\"}, not " +
                  json_util::describe_json(j));
    return nullptr;
  }
  static const std::vector<std::string> kKeys{"output", "doc", "inputs", "params", "bound", "body"};
  for (const auto& [key, _] : j.items())
    if (std::find(kKeys.begin(), kKeys.end(), key) == kKeys.end()) {
      const std::string hint = nearest_name(key, kKeys);
      error(at + "/" + key, "unknown field '" + key + "' in a code node" +
                                (hint.empty() ? "" : " (did you mean '" + hint + "'?)") + "; expected " +
                                join_choices(kKeys));
    }
  auto text = [&](const char* key, bool required) -> std::string {
    if (!j.contains(key)) {
      if (required) error(at, std::string("missing \"") + key + "\"");
      return "";
    }
    if (!j[key].is_string()) {
      error(at + "/" + key, std::string("\"") + key + "\" must be a string, not " + json_util::describe_json(j[key]));
      return "";
    }
    return j[key].get<std::string>();
  };
  const std::string output = text("output", true);
  if (auto t = port_type_from_name(output); t && *t != PortType::None) {
    def.output = *t;
  } else if (j.contains("output") && j["output"].is_string()) {
    const std::vector<std::string> outputs = code_output_names();
    const std::string hint = nearest_name(output, outputs);
    error(at + "/output", "a code node's output is " + join_choices(outputs) + ", not '" + output + "'" +
                              (hint.empty() ? "" : " (did you mean '" + hint + "'?)"));
  }
  def.doc = text("doc", false);
  def.bound_glsl = text("bound", false);
  def.instance_glsl = text("body", true);
  // Bounded before the entries are read: a hostile file cannot make thousands of params.
  for (const auto& [key, limit] : {std::pair{"params", kMaxCodeParams}, std::pair{"inputs", kMaxCodeInputs}})
    if (j.contains(key) && j[key].is_array() && j[key].size() > limit) {
      error(at + "/" + key, "a code node declares at most " + std::to_string(limit) + " " + key + ", not " +
                                std::to_string(j[key].size()));
      return nullptr;
    }
  read_metadata_ports_and_params(
      j, def, [&](const std::string& pointer, const std::string& message) { error(at + pointer, message); });
  return std::make_shared<const NodeDef>(std::move(def));
}

ojson code_to_json(const NodeDef& def) {
  ojson j;
  j["output"] = std::string(port_type_name(def.output));
  j["doc"] = def.doc;
  ojson inputs = ojson::array();
  for (const PortDef& in : def.inputs) {
    ojson o{{"name", in.name}, {"type", std::string(port_type_name(in.type))}};
    if (in.optional) o["optional"] = true;
    if (!in.default_function.empty()) o["default"] = in.default_function;
    o["doc"] = in.doc;
    inputs.push_back(std::move(o));
  }
  j["inputs"] = std::move(inputs);
  ojson params = ojson::array();
  for (const ParamDef& p : def.params) {
    ojson o{{"name", p.name}, {"type", std::string(param_type_name(p.type))}};
    if (p.type == ParamType::Enum) o["options"] = p.options;
    o["default"] = json_util::value_to_json(p.default_value);
    if (p.has_range) {
      o["min"] = json_util::value_to_json(p.min);
      o["max"] = json_util::value_to_json(p.max);
    }
    if (p.has_soft_range) {
      o["soft_min"] = json_util::value_to_json(p.soft_min);
      o["soft_max"] = json_util::value_to_json(p.soft_max);
    }
    if (p.logarithmic) o["scale"] = "log";
    if (p.loop) o["loop"] = true;
    if (!p.fast_values.empty()) {
      ojson fast = ojson::array();
      for (const std::vector<double>& v : p.fast_values)
        fast.push_back(p.type == ParamType::Bool ? ojson(v[0] != 0.0) : v.size() == 1 ? ojson(v[0]) : ojson(v));
      o["fast_values"] = std::move(fast);
    }
    o["doc"] = p.doc;
    params.push_back(std::move(o));
  }
  j["params"] = std::move(params);
  if (!def.bound_glsl.empty()) j["bound"] = def.bound_glsl;
  j["body"] = def.instance_glsl;
  return j;
}

const NodeDef* resolve_code_def(
    const Node& node, const std::string& at,
    const std::function<void(DiagnosticKind, const std::string&, const std::string&, const std::string&)>& error) {
  using K = DiagnosticKind;
  if (!node.code) {
    error(K::Structure, node.id, at, "a code node (type \"code\") needs its \"code\" object");
    return nullptr;
  }
  if (node.type != kCodeNodeType) {
    error(K::Structure, node.id, at + "/type",
          "a node with a \"code\" object has type \"code\", not '" + node.type + "'");
    return nullptr;
  }
  // A definition built in memory (the editor) gets the checks the reader made of a file's, and
  // the checks of a node file's code: so a bad edit is reported, never emitted.
  const NodeDef& def = *node.code;
  const std::string code_at = at + "/code";
  bool ok = true;
  auto fail = [&](K kind, const std::string& pointer, const std::string& message) {
    error(kind, node.id, code_at + pointer, message);
    ok = false;
  };
  if (def.output == PortType::None) fail(K::Structure, "/output", "a code node cannot be an output node");
  if (def.instance_glsl.size() > kMaxCodeBodyBytes)
    fail(K::Structure, "/body",
         "the body is " + std::to_string(def.instance_glsl.size() / 1024) + " KiB; a code node's body is limited to " +
             std::to_string(kMaxCodeBodyBytes / 1024) + " KiB");
  if (def.params.size() > kMaxCodeParams)
    fail(K::Structure, "/params", "a code node declares at most " + std::to_string(kMaxCodeParams) + " params");
  if (def.inputs.size() > kMaxCodeInputs)
    fail(K::Structure, "/inputs", "a code node declares at most " + std::to_string(kMaxCodeInputs) + " inputs");
  std::set<std::string> names;
  auto claim = [&](const std::string& name, const std::string& pointer) {
    if (!is_identifier_safe(name)) fail(K::BadId, pointer + "/name", "name '" + name + "' is not identifier-safe");
    else if (!names.insert(name).second)
      fail(K::BadId, pointer + "/name", "'" + name + "' is declared twice (inputs and params share one namespace)");
  };
  for (size_t i = 0; i < def.inputs.size(); ++i) {
    claim(def.inputs[i].name, "/inputs/" + std::to_string(i));
    if (def.inputs[i].type == PortType::None)
      fail(K::Structure, "/inputs/" + std::to_string(i) + "/type", "an input cannot have type none");
  }
  for (size_t i = 0; i < def.params.size(); ++i) {
    const ParamDef& p = def.params[i];
    const std::string pointer = "/params/" + std::to_string(i);
    claim(p.name, pointer);
    if (p.has_range && !(p.min <= p.max)) fail(K::Range, pointer + "/min", "param '" + p.name + "': min > max");
    std::string problem;
    K kind = K::BadValue;
    if (!json_util::check_value(p.default_value, p, problem, &kind))
      fail(kind, pointer + "/default", "default of param '" + p.name + "': " + problem);
  }
  if (!def.bound_glsl.empty() && def.output != PortType::Sdf)
    fail(K::Structure, "/bound", "\"bound\" belongs to sdf nodes only");
  // Text the loop guard could not see through (code_guard.h), refused at its line: the first of
  // each text, with a count of the rest (a body of 64 KiB of '#' is one line of message).
  for (const auto& [text, pointer, bound] :
       {std::tuple{&def.instance_glsl, "/body", false}, std::tuple{&def.bound_glsl, "/bound", true}}) {
    const std::vector<code_guard::Refused> refused = code_guard::refused_text(*text);
    if (refused.empty()) continue;
    const std::string more =
        refused.size() > 1 ? " (and " + std::to_string(refused.size() - 1) + " more like it)" : std::string();
    fail(K::NodeFile, pointer,
         (bound ? "" : "body line " + std::to_string(refused[0].line) + ": ") + refused[0].message + more);
  }
  if (!ok) return nullptr;
  // Placeholders at the body line they stand on (a bound is one line).
  for (const auto& [text, pointer, bound] :
       {std::tuple{&def.instance_glsl, "/body", false}, std::tuple{&def.bound_glsl, "/bound", true}})
    for (const Diagnostic& d : placeholder_problems(def, *text, 1, bound))
      fail(K::NodeFile, pointer, (bound ? "" : "body line " + std::to_string(d.line) + ": ") + d.message);
  return ok ? &def : nullptr;
}

}  // namespace fx
