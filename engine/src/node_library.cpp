#include "fx/node_library.h"

#include <algorithm>
#include <array>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "embedded_nodes.h"
#include "fx/graph.h"
#include "fx/json_reader.h"
#include "json_util.h"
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

int line_of_offset(std::string_view text, size_t offset) {
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + std::min(offset, text.size()), '\n'));
}

size_t skip_blank(std::string_view text, size_t pos = 0) {
  while (pos < text.size() && (text[pos] == ' ' || text[pos] == '\t' || text[pos] == '\n' || text[pos] == '\r'))
    ++pos;
  return pos;
}

// Checks that every $param, @input( and @input.bound placeholder in GLSL names something the
// node declares. A bound expression has no point to call an input at: only @input.bound.
void check_placeholders(const NodeDef& def, std::string_view glsl, int first_line,
                        std::vector<Diagnostic>& problems, bool bound_expression = false) {
  for (size_t i = 0; i < glsl.size(); ++i) {
    char sigil = glsl[i];
    if (sigil != '$' && sigil != '@') continue;
    size_t j = i + 1;
    while (j < glsl.size() && (std::isalnum(static_cast<unsigned char>(glsl[j])) || glsl[j] == '_')) ++j;
    std::string name(glsl.substr(i + 1, j - i - 1));
    int line = first_line + line_of_offset(glsl, i) - 1;
    if (sigil == '$' && !def.find_param(name)) {
      problems.push_back({def.source_path, line, 0, "", "",
                          "'$" + name + "' is not a param of node type '" + def.name + "'"});
    } else if (sigil == '@' && !def.find_input(name)) {
      problems.push_back({def.source_path, line, 0, "", "",
                          "'@" + name + "' is not an input of node type '" + def.name + "'"});
    } else if (sigil == '@' && glsl.substr(j).starts_with(".bound")) {
      // The input's scene bound (codegen/bounds.cpp): only sdf inputs have one.
      if (def.find_input(name)->type != PortType::Sdf)
        problems.push_back({def.source_path, line, 0, "", "",
                            "'@" + name + ".bound': only sdf inputs have a bound"});
      j += 6;
    } else if (sigil == '@' && (bound_expression || j >= glsl.size() || glsl[j] != '(')) {
      problems.push_back({def.source_path, line, 0, "", "",
                          bound_expression ? "'@" + name + "' in a bound: write @" + name + ".bound"
                                           : "'@" + name + "' must be called like a function: @" + name + "(...)"});
    }
    i = j - 1;
  }
}

// An int param's values become GLSL ints, which are 32-bit.
bool fits_glsl_int(double v) { return v >= -2147483648.0 && v <= 2147483647.0; }

// Reads one param of the metadata block (`where` names it: "metadata at /params/2"), checking
// its default against its own type and range.
ParamDef parse_param(const json& j, const std::string& where, std::vector<std::string>& errors) {
  ParamDef p;
  p.name = json_util::get_string(j, "name", where, errors);
  std::string type = json_util::get_string(j, "type", where, errors);
  if (auto t = param_type_from_name(type)) {
    p.type = *t;
  } else if (!type.empty()) {
    errors.push_back(where + ": unknown param type '" + type +
                     "' (expected float, int, bool, vec2, vec3, vec4, color or enum)");
  }
  p.doc = json_util::optional_string(j, "doc", where, errors);
  if (p.type == ParamType::Enum) {
    if (!j.contains("options") || !j["options"].is_array() || j["options"].empty()) {
      errors.push_back(where + ": enum param '" + p.name + "' needs a non-empty \"options\" array");
    } else {
      for (const auto& o : j["options"]) {
        if (!o.is_string()) errors.push_back(where + ": enum param '" + p.name + "': options must be strings, not " + json_util::describe_json(o));
        p.options.push_back(o.is_string() ? o.get<std::string>() : "?");
      }
    }
  }
  if (j.contains("min") || j.contains("max")) {
    if (!j.contains("min") || !j["min"].is_number() || !j.contains("max") || !j["max"].is_number()) {
      errors.push_back(where + ": param '" + p.name + "' needs both \"min\" and \"max\" as numbers");
    } else {
      p.min = j["min"].get<double>();
      p.max = j["max"].get<double>();
      p.has_range = true;
      if (p.type == ParamType::Int && (!fits_glsl_int(p.min) || !fits_glsl_int(p.max)))
        errors.push_back(where + ": int param '" + p.name + "' has a range beyond a 32-bit GLSL int");
    }
  }
  if (j.contains("soft_min") || j.contains("soft_max")) {
    if (!j.value("soft_min", json()).is_number() || !j.value("soft_max", json()).is_number()) {
      errors.push_back(where + ": param '" + p.name + "' needs both \"soft_min\" and \"soft_max\" as numbers");
    } else {
      p.soft_min = j["soft_min"].get<double>();
      p.soft_max = j["soft_max"].get<double>();
      p.has_soft_range = true;
      if (!(p.soft_min < p.soft_max) || (p.has_range && (p.soft_min < p.min || p.soft_max > p.max)))
        errors.push_back(where + ": param '" + p.name + "': soft_min < soft_max must lie within min and max");
    }
  }
  if (j.contains("scale")) {
    const std::string scale = j["scale"].is_string() ? j["scale"].get<std::string>() : "";
    if (scale == "log") p.logarithmic = true;
    else if (scale != "linear") errors.push_back(where + ": param '" + p.name + "': \"scale\" is \"linear\" or \"log\"");
  }
  if (!j.contains("default")) {
    errors.push_back(where + ": param '" + p.name + "' has no \"default\"");
    return p;
  }
  std::string problem;
  if (auto v = json_util::value_for_param(j["default"], p, problem)) {
    p.default_value = *v;
  } else {
    errors.push_back(where + ": default of param '" + p.name + "': " + problem);
  }
  return p;
}

// Reads one input of the metadata block (`where` names it: "metadata at /inputs/0").
PortDef parse_input(const json& j, const std::string& where, std::vector<std::string>& errors) {
  PortDef port;
  port.name = json_util::get_string(j, "name", where, errors);
  std::string type = json_util::get_string(j, "type", where, errors);
  auto t = port_type_from_name(type);
  if (!t || *t == PortType::None) errors.push_back(where + ": input '" + port.name + "' has unknown type '" + type + "'");
  else port.type = *t;
  if (j.contains("optional")) {
    if (j["optional"].is_boolean()) port.optional = j["optional"].get<bool>();
    else errors.push_back(where + ": \"optional\" must be true or false, not " + json_util::describe_json(j["optional"]));
  }
  port.default_function = json_util::optional_string(j, "default", where, errors);
  if (!port.default_function.empty() && !is_identifier_safe(port.default_function))
    errors.push_back(where + ": input '" + port.name + "' default must name a GLSL function");
  port.doc = json_util::optional_string(j, "doc", where, errors);
  return port;
}

}  // namespace

std::string_view port_type_name(PortType t) {
  for (const auto& e : kPortTypes)
    if (e.type == t) return e.name;
  return "?";
}

std::optional<PortType> port_type_from_name(std::string_view name) {
  for (const auto& e : kPortTypes)
    if (e.name == name) return e.type;
  return std::nullopt;
}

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

bool is_node_file(std::string_view text) {
  return text.substr(skip_blank(text)).starts_with(kMetadataOpen);
}

NodeDef parse_node_file(std::string_view text, const std::string& path) {
  auto fail = [&](int line, std::string message) {
    throw InputError({{path, line, 0, "", "", std::move(message)}});
  };
  size_t open = skip_blank(text);
  if (!text.substr(open).starts_with(kMetadataOpen))
    fail(1, "a node file must start with a '/* fxnode { ... } */' metadata block");
  size_t json_begin = open + kMetadataOpen.size();
  size_t close = text.find(kMetadataClose, json_begin);
  if (close == std::string_view::npos) fail(line_of_offset(text, open), "metadata block is not closed with '*/'");

  std::string_view meta_text = text.substr(json_begin, close - json_begin);
  json meta;
  try {
    meta = parse_json_bounded(meta_text, path, {"metadata JSON", nullptr});
  } catch (const InputError& e) {
    // Positions in the metadata text become lines of the file (node-file messages name lines).
    const Diagnostic& d = e.diagnostics().front();
    std::string message = d.pointer.empty() ? d.message : "at " + d.pointer + ": " + d.message;
    fail(line_of_offset(text, json_begin) + std::max(d.line, 1) - 1, message);
  }
  int meta_line = line_of_offset(text, open);
  if (!meta.is_object()) fail(meta_line, "metadata must be a JSON object");

  std::vector<std::string> errors;
  const std::string where = "metadata";
  NodeDef def;
  def.source_path = path;
  def.name = json_util::get_string(meta, "name", where, errors);
  def.category = json_util::get_string(meta, "category", where, errors);
  def.doc = json_util::get_string(meta, "doc", where, errors);
  std::string output = json_util::get_string(meta, "output", where, errors);
  if (auto t = port_type_from_name(output)) {
    def.output = *t;
  } else if (!output.empty()) {
    errors.push_back("metadata: unknown output type '" + output + "'");
  }
  if (!def.name.empty() && !is_identifier_safe(def.name))
    errors.push_back("metadata: node name '" + def.name + "' is not identifier-safe");
  static const std::set<std::string> kKnownKeys{"name", "category", "doc", "output", "inputs", "params", "bound"};
  for (const auto& [key, _] : meta.items())
    if (!kKnownKeys.count(key)) errors.push_back("metadata: unknown field '" + key + "'");

  std::set<std::string> names;
  auto claim = [&](const std::string& name, const char* what) {
    if (!is_identifier_safe(name)) errors.push_back(std::string("metadata: ") + what + " name '" + name + "' is not identifier-safe");
    if (!names.insert(name).second) errors.push_back("metadata: '" + name + "' is declared twice (inputs and params share one namespace)");
  };
  // Each entry of "inputs" and "params" must be an object; anything else is reported and left out.
  auto entries = [&](const char* key, auto read_one) {
    if (!meta.contains(key)) return;
    const json& list = meta[key];
    if (!list.is_array()) {
      errors.push_back(std::string("metadata: \"") + key + "\" must be an array, not " + json_util::describe_json(list));
      return;
    }
    for (size_t i = 0; i < list.size(); ++i) {
      const std::string at = std::string("metadata at /") + key + "/" + std::to_string(i);
      if (!list[i].is_object()) errors.push_back(at + ": must be an object with \"name\" and \"type\", not " + json_util::describe_json(list[i]));
      else read_one(list[i], at);
    }
  };
  entries("inputs", [&](const json& j, const std::string& at) {
    PortDef port = parse_input(j, at, errors);
    claim(port.name, "input");
    def.inputs.push_back(std::move(port));
  });
  entries("params", [&](const json& j, const std::string& at) {
    ParamDef p = parse_param(j, at, errors);
    claim(p.name, "param");
    def.params.push_back(std::move(p));
  });
  def.bound_glsl = json_util::optional_string(meta, "bound", where, errors);
  if (!def.bound_glsl.empty() && def.output != PortType::Sdf)
    errors.push_back("metadata: \"bound\" belongs to sdf nodes only");
  if (!errors.empty()) {
    std::vector<Diagnostic> diags;
    for (auto& e : errors) diags.push_back({path, meta_line, 0, "", "", e});
    throw InputError(std::move(diags));
  }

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

  std::vector<Diagnostic> problems;
  check_placeholders(def, def.instance_glsl, def.instance_line, problems);
  check_placeholders(def, def.bound_glsl, meta_line, problems, true);
  for (size_t i = 0; i < def.library_glsl.size(); ++i)
    if (def.library_glsl[i] == '$' || def.library_glsl[i] == '@')
      problems.push_back({path, def.library_line + line_of_offset(def.library_glsl, i) - 1, 0, "", "",
                          "placeholders ($param, @input) belong in the instance body, not the library code"});
  if (!problems.empty()) throw InputError(std::move(problems));
  return def;
}

void NodeLibrary::add_file(std::string_view text, const std::string& path, bool is_prelude_fragment,
                           std::vector<Diagnostic>& problems) {
  if (is_prelude_fragment) {
    prelude_ += "// ---- " + path + "\n";
    prelude_ += text;
    if (!prelude_.ends_with('\n')) prelude_ += '\n';
    return;
  }
  try {
    add(parse_node_file(text, path));
  } catch (const InputError& e) {
    problems.insert(problems.end(), e.diagnostics().begin(), e.diagnostics().end());
  } catch (const std::exception& e) {
    // Not expected (every field is checked), but one bad file must never stop the library loading.
    problems.push_back({path, 0, 0, "", "", std::string("cannot read the node file: ") + e.what()});
  }
}

NodeLibrary NodeLibrary::builtin() {
  NodeLibrary lib;
  // prelude.glsl first: the other fragments and every node build on its types.
  for (const auto& f : embedded_node_files())
    if (f.path == "core/prelude.glsl") lib.add_file(f.content, "nodes/" + std::string(f.path), true, lib.problems_);
  for (const auto& f : embedded_node_files()) {
    if (f.path == "core/prelude.glsl") continue;
    bool fragment = !is_node_file(f.content);
    lib.add_file(f.content, "nodes/" + std::string(f.path), fragment, lib.problems_);
  }
  return lib;
}

void NodeLibrary::add_directory(const std::filesystem::path& dir, std::vector<Diagnostic>& problems) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    problems.push_back({dir.string(), 0, 0, "", "", "node folder does not exist or is not a folder"});
    return;
  }
  std::vector<fs::path> files;
  for (auto it = fs::recursive_directory_iterator(dir, ec); !ec && it != fs::recursive_directory_iterator();
       it.increment(ec))
    if (it->is_regular_file() && it->path().extension() == ".glsl") files.push_back(it->path());
  std::sort(files.begin(), files.end());
  for (const auto& path : files) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream buffer;
    buffer << in.rdbuf();
    if (!in && !in.eof()) {
      problems.push_back({path.string(), 0, 0, "", "", "cannot read node file"});
      continue;
    }
    std::string text = buffer.str();
    add_file(text, path.string(), !is_node_file(text), problems);
  }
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
