// SPDX-License-Identifier: MIT
// Node groups: the group JSON (read, written, hashed), the definition a group presents to its
// graph, and validate_graph's hook for group nodes (docs/graph-format.md, "Groups").
#include <cstdio>
#include <cstdlib>
#include <map>
#include <mutex>
#include <set>

#include "fx/atomic_write.h"
#include "fx/code_node.h"
#include "fx/graph_validation.h"
#include "group_io.h"
#include "json_util.h"
#include "text_util.h"

namespace fx {

using nlohmann::json;
using ojson = nlohmann::ordered_json;

namespace {

bool parse_end(const std::string& text, Endpoint& out) {
  auto dot = text.find('.');
  if (dot == std::string::npos || text.find('.', dot + 1) != std::string::npos) return false;
  out = {text.substr(0, dot), text.substr(dot + 1)};
  return !out.node.empty() && !out.port.empty();
}

std::string end_text(const Endpoint& e) { return e.node + "." + e.port; }

}  // namespace

std::shared_ptr<Group> read_group(const json& j, const std::string& at, const GroupReadHooks& hooks, bool file) {
  auto group = std::make_shared<Group>();
  auto error = [&](const std::string& pointer, const std::string& message) { hooks.error("", pointer, message); };
  if (!j.is_object()) {
    error(at, "\"group\" must be an object with nodes, links, output, inputs and params");
    return group;
  }
  std::set<std::string> keys{"name", "category", "doc", "output", "inputs", "params", "nodes", "links"};
  if (file) keys.insert({"format", "version"});
  for (const auto& [key, _] : j.items())
    if (!keys.count(key)) {
      std::string hint = nearest_name(key, {keys.begin(), keys.end()});
      error(at + "/" + key,
            "unknown field '" + key + "' in a group" + (hint.empty() ? "" : " (did you mean '" + hint + "'?)"));
    }
  auto text = [&](const json& obj, const char* key, const std::string& where) -> std::string {
    if (!obj.contains(key)) return "";
    if (!obj[key].is_string()) {
      error(where + "/" + key, std::string("\"") + key + "\" must be a string");
      return "";
    }
    return obj[key].get<std::string>();
  };
  group->name = text(j, "name", at);
  group->category = text(j, "category", at);
  group->doc = text(j, "doc", at);
  group->graph.output = text(j, "output", at);
  if (!j.contains("output")) error(at + "/output", "missing \"output\": the inner node whose out is the group's");
  if (!j.contains("nodes") || !j["nodes"].is_array()) {
    error(at + "/nodes", "\"nodes\" must be an array of the group's inner nodes");
  } else {
    for (size_t i = 0; i < j["nodes"].size(); ++i)
      group->graph.nodes.push_back(hooks.read_node(j["nodes"][i], at + "/nodes/" + std::to_string(i)));
  }
  if (j.contains("links")) {
    if (!j["links"].is_array()) error(at + "/links", "\"links\" must be an array");
    else
      for (size_t k = 0; k < j["links"].size(); ++k)
        group->graph.links.push_back(hooks.read_link(j["links"][k], at + "/links/" + std::to_string(k)));
  }
  auto list = [&](const char* key) -> const json* {
    if (!j.contains(key)) return nullptr;
    if (!j[key].is_array()) {
      error(at + "/" + key, std::string("\"") + key + "\" must be an array");
      return nullptr;
    }
    return &j[key];
  };
  if (const json* inputs = list("inputs")) {
    for (size_t i = 0; i < inputs->size(); ++i) {
      const json& p = (*inputs)[i];
      const std::string where = at + "/inputs/" + std::to_string(i);
      if (!p.is_object()) {
        error(where, "a group input must be an object {\"name\", \"to\": [\"node.port\", ...]}");
        continue;
      }
      for (const auto& [key, _] : p.items())
        if (key != "name" && key != "to" && key != "doc")
          error(where + "/" + key, "unknown field '" + key + "' (expected name, to, doc)");
      GroupInput in{text(p, "name", where), {}, text(p, "doc", where)};
      if (!p.contains("to") || !p["to"].is_array() || p["to"].empty()) {
        error(where + "/to", "\"to\" must be a non-empty array of \"node.port\"");
      } else {
        for (size_t k = 0; k < p["to"].size(); ++k) {
          Endpoint e;
          if (p["to"][k].is_string() && parse_end(p["to"][k].get<std::string>(), e)) in.to.push_back(e);
          else error(where + "/to/" + std::to_string(k), "must be a string \"node.port\"");
        }
      }
      group->inputs.push_back(std::move(in));
    }
  }
  if (const json* params = list("params")) {
    for (size_t i = 0; i < params->size(); ++i) {
      const json& p = (*params)[i];
      const std::string where = at + "/params/" + std::to_string(i);
      if (!p.is_object()) {
        error(where, "an exposed param must be an object {\"name\", \"to\": \"node.param\"}");
        continue;
      }
      static const std::set<std::string> kParamKeys{"name", "to", "doc", "default", "min", "max"};
      for (const auto& [key, _] : p.items())
        if (!kParamKeys.count(key))
          error(where + "/" + key,
                "unknown field '" + key + "' (expected " + join_choices({kParamKeys.begin(), kParamKeys.end()}) + ")");
      GroupParam gp{text(p, "name", where), {}, text(p, "doc", where), std::nullopt, std::nullopt};
      if (!p.contains("to") || !p["to"].is_string() || !parse_end(p["to"].get<std::string>(), gp.to))
        error(where + "/to", "\"to\" must be a string \"node.param\"");
      if (p.contains("default")) {
        std::string problem;
        gp.default_value = json_util::json_to_value(p["default"], problem);
        if (!gp.default_value) error(where + "/default", "\"default\" " + problem);
      }
      if (p.contains("min") || p.contains("max")) {
        if (p.contains("min") && p.contains("max") && p["min"].is_number() && p["max"].is_number())
          gp.range = std::array<double, 2>{p["min"].get<double>(), p["max"].get<double>()};
        else error(where + "/min", "\"min\" and \"max\" go together, both numbers");
      }
      group->params.push_back(std::move(gp));
    }
  }
  return group;
}

ojson group_to_json(const Group& g) {
  ojson j;
  j["name"] = g.name;
  j["category"] = g.category;
  j["doc"] = g.doc;
  j["output"] = g.graph.output;
  ojson inputs = ojson::array();
  for (const auto& in : g.inputs) {
    ojson to = ojson::array();
    for (const auto& e : in.to) to.push_back(end_text(e));
    inputs.push_back({{"name", in.name}, {"to", std::move(to)}, {"doc", in.doc}});
  }
  j["inputs"] = std::move(inputs);
  ojson params = ojson::array();
  for (const auto& p : g.params) {
    ojson o{{"name", p.name}, {"to", end_text(p.to)}, {"doc", p.doc}};
    if (p.default_value) o["default"] = json_util::value_to_json(*p.default_value);
    if (p.range) {
      o["min"] = json_util::value_to_json((*p.range)[0]);
      o["max"] = json_util::value_to_json((*p.range)[1]);
    }
    params.push_back(std::move(o));
  }
  j["params"] = std::move(params);
  ojson nodes = ojson::array();
  for (const auto& n : g.graph.nodes) nodes.push_back(node_json(n));
  j["nodes"] = std::move(nodes);
  ojson links = ojson::array();
  for (const auto& l : g.graph.links) links.push_back({{"from", end_text(l.from)}, {"to", end_text(l.to)}});
  j["links"] = std::move(links);
  return j;
}

std::string serialize_group_file(const Group& group) {
  ojson root;
  root["format"] = kGroupFileFormat;
  root["version"] = kGroupFileVersion;
  const ojson body = group_to_json(group);
  for (const auto& [key, value] : body.items()) root[key] = value;
  return json_util::dump_readable(root) + "\n";
}

std::string group_hash(const Group& group) {
  // Positions are layout, not meaning: moving a node inside a group file keeps old graphs valid.
  Group meaning = group;
  for (auto& n : meaning.graph.nodes) n.position = {0, 0};
  const std::string text = group_to_json(meaning).dump();
  std::uint64_t h = 1469598103934665603ull;  // FNV-1a 64
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

void save_group_file(const Group& group, const std::filesystem::path& path) {
  write_file_atomically(path, serialize_group_file(group));
}

std::filesystem::path user_node_folder() {
  if (const char* env = std::getenv("FXPLORER_NODES"); env && *env) {
    std::string first(env);
    first = first.substr(0, first.find(':'));
    if (!first.empty()) return first;
  }
  if (const char* xdg = std::getenv("XDG_DATA_HOME"); xdg && *xdg) return std::filesystem::path(xdg) / "fxplorer/nodes";
  const char* home = std::getenv("HOME");
  return std::filesystem::path(home && *home ? home : ".") / ".local/share/fxplorer/nodes";
}

const Group* group_of(const Node& node, const NodeLibrary& library) {
  if (node.group) return node.group.get();
  const NodeDef* def = library.find(node.type);
  return def && def->group ? def->group.get() : nullptr;
}

const NodeDef* node_def_of(const Node& node, const NodeLibrary& library) {
  if (!node.group) return definition_of(node, library);
  // Groups are immutable and shared between undo steps: one definition each, keeping the group
  // alive so that its address is never reused for another. An editor session makes a few.
  struct Entry {
    std::shared_ptr<const Group> group;
    const NodeLibrary* library;
    std::unique_ptr<NodeDef> def;
  };
  static std::mutex mutex;
  static std::vector<Entry> cache;
  std::lock_guard lock(mutex);
  for (const Entry& e : cache)
    if (e.group == node.group && e.library == &library) return e.def.get();
  std::vector<Diagnostic> problems;
  auto def = group_node_def(*node.group, library, node.id + "/", "", "", problems, false);
  if (cache.size() > 4096) cache.erase(cache.begin(), cache.begin() + 2048);
  cache.push_back({node.group, &library, def ? std::make_unique<NodeDef>(std::move(*def)) : nullptr});
  return cache.back().def.get();
}

std::optional<NodeDef> group_node_def(const Group& group, const NodeLibrary& library, const std::string& path,
                                      const std::string& at, const std::string& filename,
                                      std::vector<Diagnostic>& problems, bool validate_inner) {
  const size_t before = problems.size();
  const std::string self = path.empty() ? "" : path.substr(0, path.size() - 1);
  auto error = [&](DiagnosticKind kind, const std::string& pointer, const std::string& message) {
    problems.push_back({filename, 0, 0, self, pointer, message, kind});
  };
  // The inner graph gets every check a graph gets, except the output-node ones: a group's output
  // is an inner node's out, checked below.
  std::vector<std::unique_ptr<NodeDef>> storage;
  for (Diagnostic d : validate_inner ? validate_graph(group.graph, library, filename) : std::vector<Diagnostic>{}) {
    if (d.kind == DiagnosticKind::Output) continue;
    d.node_id = d.node_id.empty() ? self : path + d.node_id;
    d.pointer = at + d.pointer;
    problems.push_back(std::move(d));
  }
  // The inner nodes' definitions, an inner group's without validating it again (the
  // validate_graph above did, once), so nesting costs linear time per level.
  std::map<std::string, const NodeDef*> known;
  auto def_of = [&](const std::string& id) -> const NodeDef* {
    if (auto it = known.find(id); it != known.end()) return it->second;
    const Node* n = group.graph.find(id);
    const NodeDef* found = nullptr;
    if (n && n->group) {
      std::vector<Diagnostic> reported_above;
      if (auto d = group_node_def(*n->group, library, "", "", filename, reported_above, false)) {
        storage.push_back(std::make_unique<NodeDef>(std::move(*d)));
        found = storage.back().get();
      }
    } else if (n) {
      found = definition_of(*n, library);
    }
    return known[id] = found;
  };
  NodeDef def;
  def.name = group.name.empty() ? kInlineGroupType : group.name;
  def.category = group.category.empty() ? "group" : group.category;
  def.doc = group.doc;
  def.source_path = filename;
  const NodeDef* out = def_of(group.graph.output);
  if (!out) error(DiagnosticKind::Output, at + "/output", "group output '" + group.graph.output + "' is no inner node");
  else if (out->output == PortType::None)
    error(DiagnosticKind::Output, at + "/output",
          "group output '" + group.graph.output + "' is an output node; a group's output is a node's out");
  else def.output = out->output;

  std::set<std::string> names;
  auto claim = [&](const std::string& name, const std::string& pointer) {
    if (!is_identifier_safe(name))
      error(DiagnosticKind::BadId, pointer + "/name", "group port or param name '" + name + "' is not identifier-safe");
    else if (!names.insert(name).second)
      error(DiagnosticKind::BadId, pointer + "/name", "group port or param name '" + name + "' is used twice");
  };
  // Each link into the group must find the inner end it stands for free.
  std::set<std::string> driven;
  for (const Link& l : group.graph.links) driven.insert(end_text(l.to));
  for (size_t i = 0; i < group.inputs.size(); ++i) {
    const GroupInput& in = group.inputs[i];
    const std::string where = at + "/inputs/" + std::to_string(i);
    claim(in.name, where);
    PortDef port{in.name, PortType::Sdf, true, "", in.doc};
    bool typed = false;
    for (size_t k = 0; k < in.to.size(); ++k) {
      const Endpoint& e = in.to[k];
      const std::string to_at = where + "/to/" + std::to_string(k);
      const NodeDef* d = def_of(e.node);
      if (!d) {
        error(DiagnosticKind::BadLink, to_at, "group input '" + in.name + "' feeds missing node '" + e.node + "'");
        continue;
      }
      std::optional<PortType> type;
      bool optional = true;
      if (const PortDef* p = d->find_input(e.port)) {
        type = p->type;
        optional = p->optional;
      } else if (const ParamDef* p = d->find_param(e.port)) {
        if (p->type == ParamType::Float || p->type == ParamType::Int || p->type == ParamType::Bool)
          type = PortType::Float;
        else if (p->type == ParamType::Vec3 || p->type == ParamType::Color) type = PortType::Vec3;
      }
      if (!type) {
        error(DiagnosticKind::BadLink, to_at,
              "group input '" + in.name + "': " + end_text(e) + " is no input or linkable param");
        continue;
      }
      if (driven.count(end_text(e)))
        error(DiagnosticKind::BadLink, to_at,
              "group input '" + in.name + "': " + end_text(e) + " is already linked inside the group");
      if (typed && *type != port.type)
        error(DiagnosticKind::TypeMismatch, to_at,
              "group input '" + in.name + "' feeds ports of different types (" +
                  std::string(port_type_name(port.type)) + " and " + std::string(port_type_name(*type)) + ")");
      port.type = *type;
      port.optional = port.optional && optional;
      typed = true;
    }
    def.inputs.push_back(std::move(port));
  }
  for (size_t i = 0; i < group.params.size(); ++i) {
    const GroupParam& gp = group.params[i];
    const std::string where = at + "/params/" + std::to_string(i);
    claim(gp.name, where);
    const NodeDef* d = def_of(gp.to.node);
    const ParamDef* inner = d ? d->find_param(gp.to.port) : nullptr;
    if (!inner) {
      error(DiagnosticKind::UnknownParam, where + "/to",
            "exposed param '" + gp.name + "': " + end_text(gp.to) + " is no param of an inner node");
      continue;
    }
    if (driven.count(end_text(gp.to)))
      error(DiagnosticKind::BadLink, where + "/to",
            "exposed param '" + gp.name + "': " + end_text(gp.to) + " is driven by a link inside the group");
    ParamDef p = *inner;
    p.name = gp.name;
    if (!gp.doc.empty()) p.doc = gp.doc;
    if (gp.range) {
      auto [lo, hi] = *gp.range;
      if (!(lo <= hi) || (inner->has_range && (lo < inner->min || hi > inner->max))) {
        error(DiagnosticKind::Range, where + "/min",
              "exposed param '" + gp.name + "': min <= max must lie within " + end_text(gp.to) + "'s range");
      } else {
        p.min = lo;
        p.max = hi;
        p.has_range = true;
        if (p.has_soft_range && (p.soft_min < lo || p.soft_max > hi)) p.has_soft_range = false;
      }
    }
    // The default: the group's, else the inner node's value, else the inner type's default.
    const Node* n = group.graph.find(gp.to.node);
    if (gp.default_value) p.default_value = *gp.default_value;
    else if (auto it = n->params.find(gp.to.port); it != n->params.end()) p.default_value = it->second;
    std::string problem;
    DiagnosticKind kind = DiagnosticKind::BadValue;
    if (!json_util::check_value(p.default_value, p, problem, &kind))
      error(kind, where + "/default", "exposed param '" + gp.name + "' default: " + problem);
    def.params.push_back(std::move(p));
  }
  if (problems.size() != before) return std::nullopt;
  return def;
}

namespace {
std::string missing_group_message(const std::string& type, const std::string& hash) {
  return "unknown node type '" + type + "': a saved group (group_hash " + hash +
         ") that is not installed here; get its group file " + type +
         ".json from whoever sent the graph and put it in " + user_node_folder().string() +
         " (or pass its folder with --nodes DIR)";
}
}  // namespace

const NodeDef* resolve_node_def(
    const Node& node, const std::string& at, const NodeLibrary& library, const std::string& filename,
    std::vector<std::unique_ptr<NodeDef>>& storage,
    const std::function<void(DiagnosticKind, const std::string&, const std::string&, const std::string&)>& error) {
  using K = DiagnosticKind;
  if (!node.group) {
    if (node.type == kInlineGroupType) {
      error(K::Structure, node.id, at, "an inline group node (type \"group\") needs its \"group\" object");
      return nullptr;
    }
    const NodeDef* def = library.find(node.type);
    if (!def && !node.group_hash.empty()) {
      // A saved group ("save group as node") that this machine does not have: how a shared
      // graph meets someone else. Reported here, since the caller skips a node this returns
      // null for.
      error(K::UnknownNodeType, node.id, at + "/type", missing_group_message(node.type, node.group_hash));
      return nullptr;
    }
    if (def && !node.group_hash.empty()) {
      if (!def->group) {
        error(K::Structure, node.id, at + "/group_hash",
              "\"group_hash\" on a node of type '" + node.type + "', which is not a library group");
      } else if (node.group_hash != def->group_hash) {
        error(K::NodeFile, node.id, at + "/group_hash",
              "group '" + node.type + "' has changed since this graph was saved (saved with " + node.group_hash + ", " +
                  def->source_path + " is now " + def->group_hash +
                  "): check the picture, then set \"group_hash\" to the new value or remove it to accept the change");
        return nullptr;
      }
    }
    return def;
  }
  if (node.type != kInlineGroupType) {
    error(K::Structure, node.id, at + "/type",
          "a node with a \"group\" object has type \"group\", not '" + node.type + "'");
    return nullptr;
  }
  std::vector<Diagnostic> problems;
  auto def = group_node_def(*node.group, library, node.id + "/", at + "/group", filename, problems);
  for (const Diagnostic& d : problems) error(d.kind, d.node_id, d.pointer, d.message);
  if (!def) return nullptr;
  storage.push_back(std::make_unique<NodeDef>(std::move(*def)));
  return storage.back().get();
}

}  // namespace fx

namespace fx {

namespace {

// The node types a group's graph names, its inline groups' inner graphs included (iterative:
// nesting in memory has no JSON depth limit).
std::set<std::string> types_used(const Group& group) {
  std::set<std::string> types;
  std::vector<const Graph*> todo{&group.graph};
  while (!todo.empty()) {
    const Graph* g = todo.back();
    todo.pop_back();
    for (const Node& n : g->nodes) {
      if (n.group) todo.push_back(&n.group->graph);
      else types.insert(n.type);
    }
  }
  return types;
}

// Whether `group`, added to `library` as type `name`, would contain itself: its graph (through
// inline groups and the library groups it uses, as the library resolves them now) names `name`.
// Walked breadth first, each library group once and no deeper than flattening goes (a chain
// past kMaxGroupDepth is refused when a graph uses it), so a long chain of group files costs
// linear time per file.
bool would_contain_itself(const Group& group, const std::string& name, const NodeLibrary& library) {
  std::set<const Group*> seen;
  std::vector<const Graph*> level{&group.graph};
  for (int depth = 0; depth < kMaxGroupDepth && !level.empty(); ++depth) {
    std::vector<const Graph*> next;
    for (size_t k = 0; k < level.size(); ++k)
      for (const Node& n : level[k]->nodes) {
        if (n.group) {
          level.push_back(&n.group->graph);  // inline: the same depth of library groups
          continue;
        }
        if (n.type == name) return true;
        const NodeDef* def = library.find(n.type);
        if (def && def->group && seen.insert(def->group.get()).second) next.push_back(&def->group->graph);
      }
    level = std::move(next);
  }
  return false;
}

}  // namespace

void NodeLibrary::add_group_files(const std::vector<std::pair<std::string, std::string>>& files,
                                  std::vector<Diagnostic>& problems) {
  struct Pending {
    std::string path;
    Group group;
    std::vector<size_t> dependents;  // pending groups that use this one's name
    size_t waiting_for = 0;          // pending groups this one uses, not added yet
  };
  std::vector<Pending> pending;
  for (const auto& [path, text] : files) {
    try {
      Group g = parse_group_file(text, path);
      if (!is_identifier_safe(g.name) || g.name == kInlineGroupType) {
        problems.push_back({path, 0, 0, "", "/name",
                            "a group file needs a \"name\": identifier-safe, not \"group\" (it becomes a node type)",
                            DiagnosticKind::NodeFile});
        continue;
      }
      pending.push_back({path, std::move(g), {}, 0});
    } catch (const InputError& e) {
      problems.insert(problems.end(), e.diagnostics().begin(), e.diagnostics().end());
    }
  }
  // A group built on another group file of this set waits for it, even when the library already
  // has a type of that name: the file replaces it, so that is the type the graph will get. One
  // pass of Kahn's algorithm, the ready ones in file order (a later file of the same name wins).
  std::map<std::string, std::vector<size_t>> by_name;
  for (size_t i = 0; i < pending.size(); ++i) by_name[pending[i].group.name].push_back(i);
  for (size_t i = 0; i < pending.size(); ++i)
    for (const std::string& type : types_used(pending[i].group))
      if (auto it = by_name.find(type); it != by_name.end())
        for (size_t used : it->second)
          if (used != i) {
            pending[used].dependents.push_back(i);
            ++pending[i].waiting_for;
          }
  std::set<size_t> ready;
  for (size_t i = 0; i < pending.size(); ++i)
    if (pending[i].waiting_for == 0) ready.insert(i);
  std::vector<bool> done(pending.size(), false);
  while (!ready.empty()) {
    const size_t i = *ready.begin();
    ready.erase(ready.begin());
    done[i] = true;
    Pending& p = pending[i];
    for (size_t d : p.dependents)
      if (--pending[d].waiting_for == 0) ready.insert(d);
    if (would_contain_itself(p.group, p.group.name, *this)) {
      // A group file named like a type its own graph uses (sphere.json holding a sphere): once
      // added, that type would be the group itself and flattening would never end. Refused;
      // the library keeps the type it had.
      problems.push_back({p.path, 0, 0, "", "/name",
                          "group '" + p.group.name + "' uses the node type '" + p.group.name +
                              "' (directly or through other groups), which it would replace: a group cannot contain "
                              "itself; give the group another name",
                          DiagnosticKind::Cycle});
      continue;
    }
    std::vector<Diagnostic> found;
    if (auto def = group_node_def(p.group, *this, p.group.name + "/", "", p.path, found)) {
      def->source_path = p.path;
      def->group_hash = group_hash(p.group);
      def->group = std::make_shared<const Group>(std::move(p.group));
      add(std::move(*def));
    } else {
      problems.insert(problems.end(), found.begin(), found.end());
    }
  }
  for (size_t i = 0; i < pending.size(); ++i)  // groups that use each other in a circle
    if (!done[i])
      problems.push_back({pending[i].path, 0, 0, "", "/nodes",
                          "group '" + pending[i].group.name + "' uses a group file that uses it (directly or not)",
                          DiagnosticKind::Cycle});
}

}  // namespace fx
