#include "fx/graph_io.h"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <set>
#include <sstream>
#include <unordered_map>

#include "graph_order.h"
#include "json_util.h"
#include "text_util.h"

namespace fx {

namespace {

using nlohmann::json;

// Positions of a parse error in the text, for "file:line:col".
void line_and_column(std::string_view text, size_t byte, int& line, int& column) {
  line = 1;
  column = 1;
  for (size_t i = 0; i < byte && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
}

bool parse_endpoint(const std::string& text, Endpoint& out) {
  auto dot = text.find('.');
  if (dot == std::string::npos || text.find('.', dot + 1) != std::string::npos) return false;
  out.node = text.substr(0, dot);
  out.port = text.substr(dot + 1);
  return !out.node.empty() && !out.port.empty();
}

// Version 0 was the draft format: links spelled their ends as four separate fields.
void migrate_v0_to_v1(json& root) {
  if (root.contains("links") && root["links"].is_array()) {
    for (auto& link : root["links"]) {
      if (!link.is_object() || !link.contains("from_node")) continue;
      json migrated;
      migrated["from"] = link.value("from_node", "") + "." + link.value("from_port", "out");
      migrated["to"] = link.value("to_node", "") + "." + link.value("to_port", "");
      link = migrated;
    }
  }
  root["version"] = 1;
}

class GraphReader {
 public:
  GraphReader(const std::string& filename) : filename_(filename) {}

  Graph read(json& root) {
    Graph g;
    if (!root.is_object()) {
      error("", "", "the top level must be a JSON object, not " + json_util::describe_json(root));
      sink_.throw_if_any();
    }
    read_header(root);
    sink_.throw_if_any();  // a wrong format or version makes everything else noise
    static const std::set<std::string> kTopKeys{"format", "version", "title", "description",
                                                "author", "output", "nodes", "links"};
    for (const auto& [key, _] : root.items())
      if (!kTopKeys.count(key))
        error("", "/" + key, "unknown field '" + key + "' (expected " + join_choices({kTopKeys.begin(), kTopKeys.end()}) + ")");
    g.title = optional_string(root, "title");
    g.description = optional_string(root, "description");
    g.author = optional_string(root, "author");
    g.output = optional_string(root, "output");
    if (!root.contains("nodes")) {
      error("", "/nodes", "missing \"nodes\": a graph needs at least its output node");
    } else if (!root["nodes"].is_array()) {
      error("", "/nodes", "\"nodes\" must be an array");
    } else {
      g.nodes.reserve(root["nodes"].size());
      for (size_t i = 0; i < root["nodes"].size(); ++i) g.nodes.push_back(read_node(root["nodes"][i], i));
    }
    if (root.contains("links")) {
      if (!root["links"].is_array()) {
        error("", "/links", "\"links\" must be an array");
      } else {
        g.links.reserve(root["links"].size());
        for (size_t k = 0; k < root["links"].size(); ++k) g.links.push_back(read_link(root["links"][k], k));
      }
    }
    return g;
  }

  DiagnosticSink& sink() { return sink_; }

 private:
  void error(const std::string& node, const std::string& pointer, const std::string& message) {
    sink_.add({filename_, 0, 0, node, pointer, message});
  }

  void read_header(json& root) {
    if (!root.contains("format")) {
      error("", "/format", "missing \"format\": expected \"fxplorer-graph\"");
    } else if (root["format"] != "fxplorer-graph") {
      error("", "/format", "format is " + root["format"].dump() + ", expected \"fxplorer-graph\": not an fxplorer graph file");
    }
    if (!root.contains("version")) {
      error("", "/version", "missing \"version\" (this build writes version " + std::to_string(kGraphFormatVersion) + ")");
      return;
    }
    const json& v = root["version"];
    if (!v.is_number_integer()) {
      error("", "/version", "\"version\" must be a whole number, not " + v.dump());
      return;
    }
    long long version = v.get<long long>();
    if (version > kGraphFormatVersion) {
      error("", "/version", "written by a newer fxplorer (format version " + std::to_string(version) +
                                "); this build reads versions up to " + std::to_string(kGraphFormatVersion));
    } else if (version < 0) {
      error("", "/version", "format version " + std::to_string(version) + " does not exist");
    } else if (version == 0) {
      migrate_v0_to_v1(root);
    }
  }

  std::string optional_string(const json& obj, const char* key) {
    if (!obj.contains(key)) return "";
    if (!obj[key].is_string()) {
      error("", std::string("/") + key, std::string("\"") + key + "\" must be a string");
      return "";
    }
    return obj[key].get<std::string>();
  }

  Node read_node(const json& j, size_t index) {
    Node n;
    const std::string at = "/nodes/" + std::to_string(index);
    if (!j.is_object()) {
      error("", at, "a node must be an object with \"id\" and \"type\", not " + json_util::describe_json(j));
      return n;
    }
    if (j.contains("id") && j["id"].is_string()) n.id = j["id"].get<std::string>();
    else error("", at + "/id", j.contains("id") ? "\"id\" must be a string" : "missing \"id\"");
    if (j.contains("type") && j["type"].is_string()) n.type = j["type"].get<std::string>();
    else error(n.id, at + "/type", j.contains("type") ? "\"type\" must be a string" : "missing \"type\"");
    static const std::set<std::string> kNodeKeys{"id", "type", "params", "position"};
    for (const auto& [key, _] : j.items())
      if (!kNodeKeys.count(key)) {
        std::string hint = nearest_name(key, {kNodeKeys.begin(), kNodeKeys.end()});
        error(n.id, at + "/" + key, "unknown field '" + key + "'" + (hint.empty() ? "" : " (did you mean '" + hint + "'?)"));
      }
    if (j.contains("position")) {
      const json& p = j["position"];
      if (p.is_array() && p.size() == 2 && p[0].is_number() && p[1].is_number() &&
          std::isfinite(p[0].get<double>()) && std::isfinite(p[1].get<double>())) {
        n.position = {p[0].get<double>(), p[1].get<double>()};
      } else {
        error(n.id, at + "/position", "\"position\" must be an array of 2 finite numbers");
      }
    }
    if (j.contains("params")) {
      if (!j["params"].is_object()) {
        error(n.id, at + "/params", "\"params\" must be an object of name: value");
      } else {
        for (const auto& [name, value] : j["params"].items()) {
          std::string problem;
          if (auto v = json_util::json_to_value(value, problem)) n.params.emplace(name, std::move(*v));
          else error(n.id, at + "/params/" + name, "param '" + name + "' " + problem);
        }
      }
    }
    return n;
  }

  Link read_link(const json& j, size_t index) {
    Link l;
    const std::string at = "/links/" + std::to_string(index);
    if (!j.is_object()) {
      error("", at, "a link must be an object {\"from\": \"node.out\", \"to\": \"node.port\"}");
      return l;
    }
    for (const char* end : {"from", "to"}) {
      Endpoint& e = std::string(end) == "from" ? l.from : l.to;
      if (!j.contains(end) || !j[end].is_string() || !parse_endpoint(j[end].get<std::string>(), e))
        error("", at + "/" + end, std::string("\"") + end + "\" must be a string \"node.port\"");
    }
    for (const auto& [key, _] : j.items())
      if (key != "from" && key != "to") error("", at + "/" + key, "unknown field '" + key + "' (expected from, to)");
    return l;
  }

  std::string filename_;
  DiagnosticSink sink_;
};

}  // namespace

std::vector<Diagnostic> validate_graph(const Graph& g, const NodeLibrary& library, const std::string& filename) {
  std::vector<Diagnostic> out;
  auto error = [&](const std::string& node, const std::string& pointer, const std::string& message) {
    out.push_back({filename, 0, 0, node, pointer, message});
  };
  const int n = static_cast<int>(g.nodes.size());
  std::unordered_map<std::string, int> index_of;
  index_of.reserve(g.nodes.size());
  std::vector<const NodeDef*> defs(n, nullptr);
  for (int i = 0; i < n; ++i) {
    const Node& node = g.nodes[i];
    const std::string at = "/nodes/" + std::to_string(i);
    if (!is_identifier_safe(node.id)) {
      error(node.id, at + "/id",
            "id '" + node.id + "' is not identifier-safe (1-64 letters, digits or _, not starting with a digit)");
    } else if (auto [it, fresh] = index_of.emplace(node.id, i); !fresh) {
      error(node.id, at + "/id", "duplicate id '" + node.id + "' (first used at /nodes/" + std::to_string(it->second) + ")");
    }
    defs[i] = library.find(node.type);
    if (!defs[i]) {
      std::string hint = library.nearest(node.type);
      error(node.id, at + "/type", "unknown node type '" + node.type + "'" +
                                       (hint.empty() ? "" : " (did you mean '" + hint + "'?)"));
      continue;
    }
    for (const auto& [name, value] : node.params) {
      const ParamDef* p = defs[i]->find_param(name);
      if (!p) {
        std::vector<std::string> names;
        for (const auto& pd : defs[i]->params) names.push_back(pd.name);
        std::string hint = nearest_name(name, names);
        error(node.id, at + "/params/" + name,
              "unknown param '" + name + "' of node type '" + node.type + "'" +
                  (hint.empty() ? "" : " (did you mean '" + hint + "'?)") +
                  (names.empty() ? "; it has no params" : "; expected " + join_choices(names)));
        continue;
      }
      std::string problem;
      if (!json_util::check_value(value, *p, problem))
        error(node.id, at + "/params/" + name, "param '" + name + "': " + problem);
    }
  }

  // Links: both ends exist, types agree, one link per input.
  std::vector<std::vector<int>> deps(n);
  std::unordered_map<std::string, int> link_into;  // "node.port" -> link index
  for (size_t k = 0; k < g.links.size(); ++k) {
    const Link& l = g.links[k];
    const std::string at = "/links/" + std::to_string(k);
    auto from_it = index_of.find(l.from.node);
    auto to_it = index_of.find(l.to.node);
    if (l.from.node.empty() || l.to.node.empty()) continue;  // malformed, reported by the reader
    if (from_it == index_of.end()) error("", at + "/from", "link from missing node '" + l.from.node + "'");
    if (to_it == index_of.end()) error("", at + "/to", "link to missing node '" + l.to.node + "'");
    if (from_it == index_of.end() || to_it == index_of.end()) continue;
    const NodeDef* src = defs[from_it->second];
    const NodeDef* dst = defs[to_it->second];
    if (!src || !dst) continue;  // unknown type, already reported
    if (src->output == PortType::None) {
      error(l.from.node, at + "/from", "node '" + l.from.node + "' (" + src->name + ") is an output node and has no output port");
      continue;
    }
    if (l.from.port != "out") {
      error(l.from.node, at + "/from", "node '" + l.from.node + "' has no output port '" + l.from.port + "' (its output is 'out')");
      continue;
    }
    std::string src_type(port_type_name(src->output));
    if (const PortDef* in = dst->find_input(l.to.port)) {
      if (in->type != src->output) {
        error(l.to.node, at, "cannot link " + l.from.node + ".out (" + src_type + ") to " + l.to.node + "." +
                                 l.to.port + " (" + std::string(port_type_name(in->type)) + ")");
        continue;
      }
    } else if (const ParamDef* p = dst->find_param(l.to.port)) {
      bool scalar = p->type == ParamType::Float || p->type == ParamType::Int || p->type == ParamType::Bool;
      bool vector = p->type == ParamType::Vec3 || p->type == ParamType::Color;
      if (!((scalar && src->output == PortType::Float) || (vector && src->output == PortType::Vec3))) {
        error(l.to.node, at, "cannot drive param " + l.to.node + "." + l.to.port + " (" +
                                 std::string(param_type_name(p->type)) + ") from " + l.from.node + ".out (" + src_type +
                                 "); float params take float nodes, vec3 and colour params take vec3 nodes");
        continue;
      }
    } else {
      std::vector<std::string> names;
      for (const auto& in : dst->inputs) names.push_back(in.name);
      for (const auto& pd : dst->params) names.push_back(pd.name);
      std::string hint = nearest_name(l.to.port, names);
      error(l.to.node, at + "/to", "node type '" + dst->name + "' has no input or param '" + l.to.port + "'" +
                                       (hint.empty() ? "" : " (did you mean '" + hint + "'?)"));
      continue;
    }
    auto [it, fresh] = link_into.emplace(l.to.node + "." + l.to.port, static_cast<int>(k));
    if (!fresh) {
      error(l.to.node, at, "input " + l.to.node + "." + l.to.port + " has two links: /links/" +
                               std::to_string(it->second) + " and " + at);
      continue;
    }
    deps[to_it->second].push_back(from_it->second);
  }

  // Cycles anywhere in the graph, named by their nodes.
  std::vector<int> cycle;
  std::vector<bool> all(n, true);
  if (topological_order(deps, all, &cycle).size() < static_cast<size_t>(n) && !cycle.empty()) {
    std::string path;
    for (int i : cycle) path += g.nodes[i].id + " -> ";
    path += g.nodes[cycle.front()].id;
    error(g.nodes[cycle.front()].id, "/nodes/" + std::to_string(cycle.front()), "cycle: " + path);
  }

  // The output node.
  if (!g.output.empty()) {
    auto it = index_of.find(g.output);
    if (it == index_of.end()) error("", "/output", "output node '" + g.output + "' does not exist");
    else if (defs[it->second] && defs[it->second]->output != PortType::None)
      error(g.output, "/output", "node '" + g.output + "' (" + g.nodes[it->second].type + ") is not an output node; use a 'render' node");
  } else {
    std::vector<std::string> sinks;
    for (int i = 0; i < n; ++i)
      if (defs[i] && defs[i]->output == PortType::None) sinks.push_back(g.nodes[i].id);
    if (sinks.empty()) error("", "/nodes", "no output node: add a 'render' node and link the scene to it");
    else if (sinks.size() > 1) error("", "/output", "several output nodes (" + join_choices(sinks, " and ") + "); name one in \"output\"");
  }
  return out;
}

Graph parse_graph(std::string_view text, const std::string& filename, const NodeLibrary& library) {
  auto fail = [&](int line, int column, const std::string& message) {
    throw InputError({{filename, line, column, "", "", message}});
  };
  if (text.size() > kMaxGraphFileBytes)
    fail(0, 0, "file is " + std::to_string(text.size() / (1024 * 1024)) + " MiB; graph files are limited to " +
                   std::to_string(kMaxGraphFileBytes / (1024 * 1024)) + " MiB");
  if (text.find_first_not_of(" \t\r\n") == std::string_view::npos) fail(0, 0, "file is empty: expected a JSON graph");
  json root;
  try {
    root = json::parse(text);
  } catch (const json::parse_error& e) {
    int line = 0, column = 0;
    line_and_column(text, e.byte > 0 ? e.byte - 1 : 0, line, column);
    std::string what = e.what();
    auto pos = what.find("syntax error");
    fail(line, column, "invalid JSON: " + (pos == std::string::npos ? what : what.substr(pos)));
  }
  GraphReader reader(filename);
  Graph g = reader.read(root);
  reader.sink().throw_if_any();
  if (g.output.empty()) {
    // Default: the single output node. validate_graph reports none or several.
    const Node* sink = nullptr;
    int sinks = 0;
    for (const auto& node : g.nodes)
      if (const NodeDef* def = library.find(node.type); def && def->output == PortType::None) {
        sink = &node;
        ++sinks;
      }
    if (sinks == 1) g.output = sink->id;
  }
  auto problems = validate_graph(g, library, filename);
  if (!problems.empty()) throw InputError(std::move(problems));
  return g;
}

Graph load_graph_file(const std::filesystem::path& path, const NodeLibrary& library) {
  std::error_code ec;
  const std::string name = path.string();
  if (!std::filesystem::exists(path, ec)) throw InputError({{name, 0, 0, "", "", "no such file"}});
  if (std::filesystem::is_directory(path, ec)) throw InputError({{name, 0, 0, "", "", "is a folder, not a graph file"}});
  auto size = std::filesystem::file_size(path, ec);
  if (!ec && size > kMaxGraphFileBytes)
    throw InputError({{name, 0, 0, "", "", "file is " + std::to_string(size / (1024 * 1024)) +
                                               " MiB; graph files are limited to " +
                                               std::to_string(kMaxGraphFileBytes / (1024 * 1024)) + " MiB"}});
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError({{name, 0, 0, "", "", std::string("cannot open: ") + std::strerror(errno)}});
  std::stringstream buffer;
  buffer << in.rdbuf();
  return parse_graph(buffer.str(), name, library);
}

std::string serialize_graph(const Graph& g) {
  using ojson = nlohmann::ordered_json;
  ojson root;
  root["format"] = "fxplorer-graph";
  root["version"] = kGraphFormatVersion;
  root["title"] = g.title;
  root["description"] = g.description;
  root["author"] = g.author;
  root["output"] = g.output;
  ojson nodes = ojson::array();
  for (const auto& n : g.nodes) {
    ojson node;
    node["id"] = n.id;
    node["type"] = n.type;
    node["position"] = json_util::value_to_json(std::vector<double>{n.position[0], n.position[1]});
    ojson params = ojson::object();
    for (const auto& [name, value] : n.params) params[name] = json_util::value_to_json(value);  // std::map: sorted
    node["params"] = std::move(params);
    nodes.push_back(std::move(node));
  }
  root["nodes"] = std::move(nodes);
  ojson links = ojson::array();
  for (const auto& l : g.links) {
    ojson link;
    link["from"] = l.from.node + "." + l.from.port;
    link["to"] = l.to.node + "." + l.to.port;
    links.push_back(std::move(link));
  }
  root["links"] = std::move(links);
  return root.dump(2) + "\n";
}

void write_file_atomically(const std::filesystem::path& path, std::string_view bytes) {
  namespace fs = std::filesystem;
  fs::path dir = path.parent_path().empty() ? fs::path(".") : path.parent_path();
  fs::path tmp = dir / ("." + path.filename().string() + ".tmp" + std::to_string(::getpid()));
  auto fail = [&](const std::string& what) {
    std::error_code ignore;
    fs::remove(tmp, ignore);
    throw std::runtime_error(path.string() + ": cannot write: " + what);
  };
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) fail(std::strerror(errno));
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    out.flush();
    if (!out) fail(std::strerror(errno));
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) fail(ec.message());
}

void save_graph_file(const Graph& graph, const std::filesystem::path& path) {
  write_file_atomically(path, serialize_graph(graph));
}

}  // namespace fx
