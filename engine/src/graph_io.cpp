#include "fx/graph_io.h"

#include <unistd.h>

#include <cerrno>
#include <algorithm>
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

// A short description of a JSON value for messages: scalars as written (strings cut short),
// containers by their kind (never dumped: a hostile file may nest them millions deep).
std::string quote_json(const json& j) {
  if (j.is_string()) {
    std::string s = j.get<std::string>();
    if (s.size() > 40) s = s.substr(0, 40) + "...";
    return json(s).dump();
  }
  if (j.is_primitive()) return j.dump();
  return json_util::describe_json(j);
}

std::string escape_pointer_token(const std::string& key) {
  std::string out;
  for (char c : key) {
    if (c == '~') out += "~0";
    else if (c == '/') out += "~1";
    else out += c;
  }
  return out;
}

// nlohmann's DOM builder, plus the JSON pointer of the value being read and the details of a
// parse error (position, token), which the DOM parser would otherwise throw away.
class TrackingSax : public nlohmann::detail::json_sax_dom_parser<json> {
 public:
  using Base = nlohmann::detail::json_sax_dom_parser<json>;
  explicit TrackingSax(json& root) : Base(root, true) {}

  bool null() { return value_done(Base::null()); }
  bool boolean(bool v) { return value_done(Base::boolean(v)); }
  bool number_integer(number_integer_t v) { return value_done(Base::number_integer(v)); }
  bool number_unsigned(number_unsigned_t v) { return value_done(Base::number_unsigned(v)); }
  bool number_float(number_float_t v, const string_t& s) { return value_done(Base::number_float(v, s)); }
  bool string(string_t& v) { return value_done(Base::string(v)); }
  bool binary(binary_t& v) { return value_done(Base::binary(v)); }
  bool start_object(std::size_t n) {
    frames_.push_back({false, 0, {}});
    return Base::start_object(n);
  }
  bool key(string_t& k) {
    frames_.back().key = k;
    return Base::key(k);
  }
  bool end_object() {
    frames_.pop_back();
    return value_done(Base::end_object());
  }
  bool start_array(std::size_t n) {
    frames_.push_back({true, 0, {}});
    return Base::start_array(n);
  }
  bool end_array() {
    frames_.pop_back();
    return value_done(Base::end_array());
  }
  template <class Exception>
  bool parse_error(std::size_t position, const std::string& token, const Exception& ex) {
    error_id = ex.id;
    error_position = position;
    error_token = token;
    error_what = ex.what();
    error_pointer = pointer();
    return false;
  }

  int error_id = 0;
  std::size_t error_position = 0;
  std::string error_token, error_what, error_pointer;

 private:
  struct Frame {
    bool array;
    std::size_t index;
    std::string key;
  };
  std::vector<Frame> frames_;

  bool value_done(bool ok) {
    if (!frames_.empty() && frames_.back().array) ++frames_.back().index;
    return ok;
  }
  std::string pointer() const {
    std::string out;
    for (const Frame& f : frames_) out += "/" + (f.array ? std::to_string(f.index) : escape_pointer_token(f.key));
    return out;
  }
};

// A number too large for a double (1e999): where it is, and what it said.
struct NonFinite {
  std::string pointer;
  std::string token;
  int line = 0, column = 0;
};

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
      // A field of the wrong type is kept as it is, so the reader reports it at from/to.
      auto end = [&](const char* node_key, const char* port_key, const char* default_port) -> json {
        const json node = link.contains(node_key) ? link[node_key] : json("");
        const json port = link.contains(port_key) ? link[port_key] : json(default_port);
        if (!node.is_string()) return node;
        if (!port.is_string()) return port;
        return node.get<std::string>() + "." + port.get<std::string>();
      };
      json migrated;
      migrated["from"] = end("from_node", "from_port", "out");
      migrated["to"] = end("to_node", "to_port", "");
      link = migrated;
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
    if (fragment_ && !root.contains("format") && !root.contains("version")) return;
    if (!root.contains("format")) {
      error("", "/format", "missing \"format\": expected \"fxplorer-graph\"");
    } else if (root["format"] != "fxplorer-graph") {
      error("", "/format", "format is " + quote_json(root["format"]) + ", expected \"fxplorer-graph\": not an fxplorer graph file");
    }
    if (!root.contains("version")) {
      error("", "/version", "missing \"version\" (this build writes version " + std::to_string(kGraphFormatVersion) + ")");
      return;
    }
    const json& v = root["version"];
    if (!v.is_number_integer()) {
      error("", "/version", "\"version\" must be a whole number, not " + quote_json(v));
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
  bool fragment_ = false;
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
    if (!is_identifier_safe(node.id))
      error(node.id, at + "/id",
            "id '" + node.id + "' is not identifier-safe (1-64 letters, digits or _, not starting with a digit)");
    // Unsafe ids are still indexed, so links to them do not add "missing node" noise.
    if (auto [it, fresh] = index_of.emplace(node.id, i); !fresh) {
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

namespace {

// JSON text -> Graph with every reader problem reported; no semantic checks.
Graph read_graph_text(std::string_view text, const std::string& filename, bool fragment) {
  auto fail = [&](int line, int column, const std::string& message) {
    throw InputError({{filename, line, column, "", "", message}});
  };
  if (text.size() > kMaxGraphFileBytes)
    fail(0, 0, "file is " + std::to_string(text.size() / (1024 * 1024)) + " MiB; graph files are limited to " +
                   std::to_string(kMaxGraphFileBytes / (1024 * 1024)) + " MiB");
  if (text.find_first_not_of(" \t\r\n") == std::string_view::npos) fail(0, 0, "file is empty: expected a JSON graph");
  // Parse. A number beyond double range (1e999) is a parse error to nlohmann; it is recorded with
  // its position and JSON pointer, replaced by null, and parsing goes on so that every problem
  // in the file is still reported (the null's own complaint is then rewritten below).
  std::string patched;  // a copy of the text, made only when a number has to be replaced
  std::string_view input = text;
  std::vector<NonFinite> non_finite;
  json root;
  for (;;) {
    root = json();
    TrackingSax sax(root);
    if (json::sax_parse(input, &sax)) break;
    const std::size_t pos = std::min(sax.error_position, input.size());
    const std::size_t token_start = pos >= sax.error_token.size() ? pos - sax.error_token.size() : 0;
    int line = 0, column = 0;
    if (sax.error_id == 406 && input.substr(token_start, sax.error_token.size()) == sax.error_token &&
        non_finite.size() < 16) {
      line_and_column(input, token_start, line, column);
      non_finite.push_back({sax.error_pointer, sax.error_token, line, column});
      if (patched.empty()) patched = std::string(text);
      patched.replace(token_start, sax.error_token.size(), "null");
      input = patched;
      continue;
    }
    std::string what = sax.error_what;
    auto at = what.find("syntax error");
    what = at == std::string::npos ? what : what.substr(at);
    if (sax.error_id == 406) {
      what = sax.error_token + " is not a finite number";
      line_and_column(input, token_start, line, column);
    } else if (what.find("unexpected end of input") != std::string::npos) {
      line_and_column(input, input.size(), line, column);
    } else if (what.find("unexpected string literal") != std::string::npos ||
               what.find("unexpected number literal") != std::string::npos) {
      // A value where something else belongs (often a missing comma): point at its start and show it.
      line_and_column(input, token_start, line, column);
      what += "; found " + sax.error_token;
    } else {
      // A lexer error or a misplaced bracket: the position is the last character read.
      line_and_column(input, pos > 0 ? pos - 1 : 0, line, column);
    }
    fail(line, column, "invalid JSON: " + what);
  }
  GraphReader reader(filename, fragment);
  Graph g;
  try {
    g = reader.read(root);
  } catch (const InputError&) {
  }
  if (!non_finite.empty()) {
    // Each non-finite number gives one message, at its own line, column and pointer; the
    // complaint about the null that replaced it (at the same pointer, or at the array holding
    // it) is what it becomes, keeping the node id the reader found.
    std::vector<Diagnostic> kept;
    std::vector<bool> used(non_finite.size(), false);
    for (Diagnostic d : reader.sink().items()) {
      bool replaced = false;
      for (size_t i = 0; i < non_finite.size() && !replaced; ++i) {
        const NonFinite& nf = non_finite[i];
        bool inside = nf.pointer == d.pointer ||
                      (nf.pointer.starts_with(d.pointer + "/") &&
                       nf.pointer.find('/', d.pointer.size() + 1) == std::string::npos);
        if (!inside) continue;
        if (!used[i]) {
          used[i] = true;
          kept.push_back({filename, nf.line, nf.column, d.node_id, nf.pointer,
                          nf.token + " is not a finite number (JSON numbers must fit a double)"});
        }
        replaced = true;
      }
      if (!replaced) kept.push_back(std::move(d));
    }
    for (size_t i = 0; i < non_finite.size(); ++i)
      if (!used[i])
        kept.push_back({filename, non_finite[i].line, non_finite[i].column, "", non_finite[i].pointer,
                        non_finite[i].token + " is not a finite number (JSON numbers must fit a double)"});
    throw InputError(std::move(kept));
  }
  reader.sink().throw_if_any();
  return g;
}

}  // namespace

Graph parse_graph_fragment(std::string_view text, const std::string& filename) {
  return read_graph_text(text, filename, true);
}

Graph parse_graph(std::string_view text, const std::string& filename, const NodeLibrary& library) {
  Graph g = read_graph_text(text, filename, false);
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
