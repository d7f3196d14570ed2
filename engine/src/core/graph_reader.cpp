// SPDX-License-Identifier: MIT
// The graph reader: JSON text -> Graph (format check, migration of old versions, every reader
// problem with its pointer), graph files and clipboard fragments. The semantic checks are
// graph_validation.cpp, the writer graph_writer.cpp.
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <set>
#include <sstream>

#include "animation_io.h"
#include "code_node_io.h"
#include "exposed_params.h"
#include "fx/graph_io.h"
#include "fx/json_reader.h"
#include "group_io.h"
#include "json_util.h"
#include "text_util.h"

namespace fx {

namespace {

using nlohmann::json;

// A short description of a JSON value for messages: scalars as written (strings cut short),
// containers by their kind (never dumped: a hostile file may nest them millions deep).
std::string quote_json(const json& j) {
  if (j.is_string()) {
    return json(shorten(j.get<std::string>(), 40)).dump();
  }
  if (j.is_primitive()) return j.dump();
  return json_util::describe_json(j);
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
      // A field of the wrong type is moved as it is (never copied), so the reader reports it at from/to.
      auto end = [&](const char* node_key, const char* port_key, const char* default_port) -> json {
        json* node = link.contains(node_key) ? &link[node_key] : nullptr;
        json* port = link.contains(port_key) ? &link[port_key] : nullptr;
        if (node && !node->is_string()) return std::move(*node);
        if (port && !port->is_string()) return std::move(*port);
        return (node ? node->get<std::string>() : std::string()) + "." +
               (port ? port->get<std::string>() : default_port);
      };
      json migrated;
      migrated["from"] = end("from_node", "from_port", "out");
      migrated["to"] = end("to_node", "to_port", "");
      link = std::move(migrated);
    }
  }
  root["version"] = 1;
}

class GraphReader {
 public:
  // A fragment (clipboard text) may leave out the header; a graph file may not.
  GraphReader(const std::string& filename, bool fragment = false) : filename_(filename), fragment_(fragment) {}

  Graph read(json& root) {
    Graph g;
    if (!root.is_object()) {
      error("", "", "the top level must be a JSON object, not " + json_util::describe_json(root));
      sink_.throw_if_any();
    }
    read_header(root);
    sink_.throw_if_any();  // a wrong format or version makes everything else noise
    static const std::set<std::string> kTopKeys{"format", "version", "title", "description", "author", "generator",
                                                "output", "nodes",   "links", "animation",   "exposed"};
    for (const auto& [key, _] : root.items())
      if (!kTopKeys.count(key))
        error("", "/" + key,
              "unknown field '" + key + "' (expected " + join_choices({kTopKeys.begin(), kTopKeys.end()}) + ")");
    g.title = optional_string(root, "title");
    g.description = optional_string(root, "description");
    g.author = optional_string(root, "author");
    g.generator = optional_string(root, "generator");
    g.output = optional_string(root, "output");
    if (!root.contains("nodes")) {
      error("", "/nodes", "missing \"nodes\": a graph needs at least its output node");
    } else if (!root["nodes"].is_array()) {
      error("", "/nodes", "\"nodes\" must be an array");
    } else {
      g.nodes.reserve(root["nodes"].size());
      for (size_t i = 0; i < root["nodes"].size(); ++i)
        g.nodes.push_back(read_node(root["nodes"][i], "/nodes/" + std::to_string(i)));
    }
    if (root.contains("links")) {
      if (!root["links"].is_array()) {
        error("", "/links", "\"links\" must be an array");
      } else {
        g.links.reserve(root["links"].size());
        for (size_t k = 0; k < root["links"].size(); ++k)
          g.links.push_back(read_link(root["links"][k], "/links/" + std::to_string(k)));
      }
    }
    if (root.contains("animation"))
      g.animation = read_animation(root["animation"], [this](auto& node, auto& at, auto& what) {
        error(node, at, what, DiagnosticKind::Animation);
      });
    if (root.contains("exposed"))
      g.exposed = read_exposed(root["exposed"], [this](auto& node, auto& at, auto& what) { error(node, at, what); });
    return g;
  }

  DiagnosticSink& sink() { return sink_; }

  // A node's "group" object, or a whole group file (group_io.h reads it with this reader's
  // node and link readers, so inner nodes get every check and name their path).
  std::shared_ptr<Group> read_group_object(const json& j, const std::string& at, bool file) {
    GroupReadHooks hooks{[this](const json& n, const std::string& where) { return read_node(n, where); },
                         [this](const json& l, const std::string& where) { return read_link(l, where); },
                         [this](const std::string& node, const std::string& where, const std::string& what) {
                           error(node, where, what);
                         }};
    return read_group(j, at, hooks, file);
  }

 private:
  // Reader problems are about the shape of the JSON, except a param value that no param can hold.
  // Inside a group, node ids are named by their path ("hybrid/fold1").
  void error(const std::string& node, const std::string& pointer, const std::string& message,
             DiagnosticKind kind = DiagnosticKind::Structure) {
    std::string path =
        node.empty() ? group_path_.substr(0, group_path_.empty() ? 0 : group_path_.size() - 1) : group_path_ + node;
    sink_.add({filename_, 0, 0, path, pointer, message, kind});
  }

  void read_header(json& root) {
    if (fragment_ && !root.contains("format") && !root.contains("version")) return;
    if (!root.contains("format")) {
      error("", "/format", "missing \"format\": expected \"fxplorer-graph\"");
    } else if (root["format"] != "fxplorer-graph") {
      error("", "/format",
            "format is " + quote_json(root["format"]) + ", expected \"fxplorer-graph\": not an fxplorer graph file");
    }
    if (!root.contains("version")) {
      error("", "/version",
            "missing \"version\" (this build writes version " + std::to_string(kGraphFormatVersion) + ")");
      return;
    }
    const json& v = root["version"];
    if (!v.is_number_integer()) {
      error("", "/version", "\"version\" must be a whole number, not " + quote_json(v));
      return;
    }
    long long version = v.get<long long>();
    if (version > kGraphFormatVersion) {
      error("", "/version",
            "written by a newer fxplorer (format version " + std::to_string(version) +
                "); this build reads versions up to " + std::to_string(kGraphFormatVersion));
    } else if (version < 0) {
      error("", "/version", "format version " + std::to_string(version) + " does not exist");
    } else if (version == 0) {
      migrate_v0_to_v1(root);
    }
    if (root["version"] == 1) root["version"] = 2;  // v1 -> v2 added "animation" and changed nothing else
    if (root["version"] == 2) root["version"] = 3;  // v2 -> v3 added node groups and changed nothing else
    if (root["version"] == 3) root["version"] = 4;  // v3 -> v4 added code nodes and changed nothing else
  }

  std::string optional_string(const json& obj, const char* key) {
    if (!obj.contains(key)) return "";
    if (!obj[key].is_string()) {
      error("", std::string("/") + key, std::string("\"") + key + "\" must be a string");
      return "";
    }
    return obj[key].get<std::string>();
  }

  Node read_node(const json& j, const std::string& at) {
    Node n;
    if (!j.is_object()) {
      error("", at, "a node must be an object with \"id\" and \"type\", not " + json_util::describe_json(j));
      return n;
    }
    if (j.contains("id") && j["id"].is_string()) n.id = j["id"].get<std::string>();
    else error("", at + "/id", j.contains("id") ? "\"id\" must be a string" : "missing \"id\"");
    if (j.contains("type") && j["type"].is_string()) n.type = j["type"].get<std::string>();
    else error(n.id, at + "/type", j.contains("type") ? "\"type\" must be a string" : "missing \"type\"");
    static const std::set<std::string> kNodeKeys{"id", "type", "params", "position", "group", "group_hash", "code"};
    for (const auto& [key, _] : j.items())
      if (!kNodeKeys.count(key)) {
        std::string hint = nearest_name(key, {kNodeKeys.begin(), kNodeKeys.end()});
        error(n.id, at + "/" + key,
              "unknown field '" + key + "'" + (hint.empty() ? "" : " (did you mean '" + hint + "'?)"));
      }
    if (j.contains("position")) {
      const json& p = j["position"];
      if (p.is_array() && p.size() == 2 && p[0].is_number() && p[1].is_number() && std::isfinite(p[0].get<double>()) &&
          std::isfinite(p[1].get<double>())) {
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
          else error(n.id, at + "/params/" + name, "param '" + name + "' " + problem, DiagnosticKind::BadValue);
        }
      }
    }
    if (j.contains("group_hash")) {
      if (j["group_hash"].is_string()) n.group_hash = j["group_hash"].get<std::string>();
      else error(n.id, at + "/group_hash", "\"group_hash\" must be a string");
    }
    if (j.contains("code"))
      n.code = read_code(j["code"], at + "/code",
                         [&](const std::string& where, const std::string& what) { error(n.id, where, what); });
    if (j.contains("group")) {
      const std::string outer = group_path_;
      group_path_ += n.id + "/";
      n.group = read_group_object(j["group"], at + "/group", false);
      group_path_ = outer;
    }
    return n;
  }

  Link read_link(const json& j, const std::string& at) {
    Link l;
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
  bool fragment_ = false;
  std::string group_path_;  // "hybrid/" while reading inside group 'hybrid'
  DiagnosticSink sink_;
};

}  // namespace

namespace {

std::string non_finite_message(const NonFiniteNumber& number) {
  return number.token + " is not a finite number (JSON numbers must fit a double)";
}

// The reader's complaints about the nulls that stood in for non-finite numbers (at the number's
// pointer, or at the array holding it) become one message per number, at its own line, column
// and pointer, keeping the node id the reader found. `only_numbers` tells whether nothing else
// was wrong.
std::vector<Diagnostic> merge_non_finite(const std::vector<Diagnostic>& reader_problems,
                                         const std::vector<NonFiniteNumber>& numbers, const std::string& filename,
                                         bool& only_numbers) {
  std::vector<Diagnostic> merged;
  std::vector<bool> used(numbers.size(), false);
  only_numbers = true;
  for (const Diagnostic& d : reader_problems) {
    bool replaced = false;
    for (size_t i = 0; i < numbers.size(); ++i) {
      const NonFiniteNumber& number = numbers[i];
      const bool inside =
          number.pointer == d.pointer || (number.pointer.starts_with(d.pointer + "/") &&
                                          number.pointer.find('/', d.pointer.size() + 1) == std::string::npos);
      if (!inside) continue;
      replaced = true;
      if (!used[i])
        merged.push_back({filename, number.line, number.column, d.node_id, number.pointer, non_finite_message(number),
                          DiagnosticKind::Syntax});
      used[i] = true;
    }
    if (!replaced) {
      merged.push_back(d);
      only_numbers = false;
    }
  }
  for (size_t i = 0; i < numbers.size(); ++i)
    if (!used[i])
      merged.push_back({filename, numbers[i].line, numbers[i].column, "", numbers[i].pointer,
                        non_finite_message(numbers[i]), DiagnosticKind::Syntax});
  return merged;
}

// Whether a value at this pointer can be left out with the graph still meaning what it says: a
// param (its default stands in) or a position: /nodes/N/params/NAME[/K], /nodes/N/position[/K].
bool is_param_or_position(std::string_view pointer) {
  std::vector<std::string_view> tokens;
  for (size_t start = 1; start <= pointer.size();) {
    size_t slash = std::min(pointer.find('/', start), pointer.size());
    tokens.push_back(pointer.substr(start, slash - start));
    start = slash + 1;
  }
  if (tokens.size() < 3 || tokens[0] != "nodes") return false;
  if (tokens[2] == "params") return tokens.size() == 4 || tokens.size() == 5;
  if (tokens[2] == "position") return tokens.size() == 3 || tokens.size() == 4;
  return false;
}

// JSON text -> Graph with every reader problem reported. `structure_sound` says whether the
// graph is the one the file means (so its semantic problems are worth reporting with these).
Graph read_graph_text(std::string_view text, const std::string& filename, bool fragment,
                      std::vector<Diagnostic>& problems, size_t& omitted, bool& structure_sound) {
  auto fail = [&](const std::string& message) {
    throw InputError({{filename, 0, 0, "", "", message, DiagnosticKind::Io}});
  };
  if (text.size() > kMaxGraphFileBytes)
    fail("file is " + std::to_string(text.size() / (1024 * 1024)) + " MiB; graph files are limited to " +
         std::to_string(kMaxGraphFileBytes / (1024 * 1024)) + " MiB");
  if (text.find_first_not_of(" \t\r\n") == std::string_view::npos) fail("file is empty: expected a JSON graph");
  // Numbers beyond double range are read as null and reported below, so that every other
  // problem in the file is still found in the same run.
  std::vector<NonFiniteNumber> non_finite;
  json root = parse_json_bounded(text, filename, {"JSON", &non_finite});
  GraphReader reader(filename, fragment);
  Graph g;
  bool read_whole = true;
  try {
    g = reader.read(root);
  } catch (const InputError&) {
    read_whole = false;  // the header was wrong; the rest was not read
  }
  problems = reader.sink().items();
  omitted = reader.sink().omitted();
  structure_sound = problems.empty();
  if (!non_finite.empty()) {
    bool only_numbers = false;
    problems = merge_non_finite(problems, non_finite, filename, only_numbers);
    // Without its bad param values and positions the graph is still the graph the file means,
    // so its semantic problems are reported now rather than after the numbers are fixed.
    structure_sound = read_whole && only_numbers &&
                      std::all_of(non_finite.begin(), non_finite.end(),
                                  [](const NonFiniteNumber& n) { return is_param_or_position(n.pointer); });
  }
  if (!structure_sound) throw InputError(std::move(problems), omitted);
  return g;
}

}  // namespace

Graph parse_graph_fragment(std::string_view text, const std::string& filename) {
  std::vector<Diagnostic> problems;
  size_t omitted = 0;
  bool structure_sound = true;
  Graph g = read_graph_text(text, filename, true, problems, omitted, structure_sound);
  if (!problems.empty()) throw InputError(std::move(problems), omitted);
  return g;
}

Graph parse_graph_structure(std::string_view text, const std::string& filename) {
  std::vector<Diagnostic> problems;
  size_t omitted = 0;
  bool structure_sound = true;
  Graph g = read_graph_text(text, filename, false, problems, omitted, structure_sound);
  if (!problems.empty()) throw InputError(std::move(problems), omitted);
  return g;
}

Graph parse_graph(std::string_view text, const std::string& filename, const NodeLibrary& library) {
  std::vector<Diagnostic> problems;
  size_t omitted = 0;
  bool structure_sound = true;
  Graph g = read_graph_text(text, filename, false, problems, omitted, structure_sound);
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
  auto semantic = validate_graph(g, library, filename, &omitted);
  problems.insert(problems.end(), semantic.begin(), semantic.end());
  if (!problems.empty()) throw InputError(std::move(problems), omitted);
  return g;
}

Graph load_graph_file(const std::filesystem::path& path, const NodeLibrary& library) {
  std::error_code ec;
  const std::string name = path.string();
  auto fail = [&](const std::string& message) {
    throw InputError({{name, 0, 0, "", "", message, DiagnosticKind::Io}});
  };
  if (!std::filesystem::exists(path, ec)) fail("no such file");
  if (std::filesystem::is_directory(path, ec)) fail("is a folder, not a graph file");
  auto size = std::filesystem::file_size(path, ec);
  if (!ec && size > kMaxGraphFileBytes)
    fail("file is " + std::to_string(size / (1024 * 1024)) + " MiB; graph files are limited to " +
         std::to_string(kMaxGraphFileBytes / (1024 * 1024)) + " MiB");
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(std::string("cannot open: ") + std::strerror(errno));
  std::stringstream buffer;
  buffer << in.rdbuf();
  return parse_graph(buffer.str(), name, library);
}

Group parse_group_file(std::string_view text, const std::string& filename) {
  auto fail = [&](const std::string& message) {
    throw InputError({{filename, 0, 0, "", "", message, DiagnosticKind::Io}});
  };
  if (text.size() > kMaxGraphFileBytes) fail("file is too large for a group file");
  if (text.find_first_not_of(" \t\r\n") == std::string_view::npos) fail("file is empty: expected a JSON group");
  json root = parse_json_bounded(text, filename, {"JSON", nullptr});
  GraphReader reader(filename);
  DiagnosticSink& sink = reader.sink();
  if (!root.is_object() || root.value("format", json()) != kGroupFileFormat) {
    sink.add({filename, 0, 0, "", "/format",
              std::string("not a group file: expected \"format\": \"") + kGroupFileFormat + "\"",
              DiagnosticKind::Structure});
    sink.throw_if_any();
  }
  const json& v = root.value("version", json());
  if (!v.is_number_integer() || v.get<long long>() < 1 || v.get<long long>() > kGroupFileVersion)
    sink.add(
        {filename, 0, 0, "", "/version",
         "group file version " + v.dump() + " unknown; this build reads version " + std::to_string(kGroupFileVersion),
         DiagnosticKind::Structure});
  sink.throw_if_any();
  std::shared_ptr<Group> group = reader.read_group_object(root, "", true);
  sink.throw_if_any();
  return std::move(*group);
}

}  // namespace fx
