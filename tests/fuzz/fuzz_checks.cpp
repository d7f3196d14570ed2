// SPDX-License-Identifier: MIT
#include "fuzz_checks.h"

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "fx/code_node.h"
#include "fx/codegen.h"
#include "fx/extracted_graph.h"
#include "fx/glsl_validator.h"
#include "fx/graph_io.h"
#include "fx/group.h"
#include "fx/image_io.h"
#include "fx/json_reader.h"
#include "fx/node_library.h"
#include "model/editor_document.h"

namespace fx::fuzz {
namespace {

const NodeLibrary& library() {
  static const NodeLibrary built_in = NodeLibrary::builtin();
  return built_in;
}

std::string first_problem(const InputError& e) {
  return e.diagnostics().empty() ? std::string(e.what()) : e.diagnostics().front().to_string();
}

// What a paste lands in: a valid scene with room for more nodes.
constexpr const char* kPasteBase = R"({
  "format": "fxplorer-graph", "version": 1, "output": "render",
  "nodes": [
    {"id": "ball", "type": "sphere", "position": [0, 0], "params": {"radius": 1.0}},
    {"id": "render", "type": "render", "position": [300, 0], "params": {}}
  ],
  "links": [{"from": "ball.out", "to": "render.scene"}]
})";

// One file per process, so parallel fuzzing jobs (-jobs, -fork) do not share it.
class ScratchFile {
 public:
  ~ScratchFile() {
    std::error_code ignored;
    for (const auto& p : {png_, exr_}) std::filesystem::remove(p, ignored);
  }
  // OIIO picks its reader by extension first, so an EXR-looking file is named like one.
  const std::filesystem::path& write(std::string_view bytes) {
    const bool exr = bytes.size() >= 4 && bytes.substr(0, 4) == std::string_view("\x76\x2f\x31\x01", 4);
    const std::filesystem::path& path = exr ? exr_ : png_;
    std::ofstream(path, std::ios::binary | std::ios::trunc)
        .write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    return path;
  }

 private:
  std::filesystem::path stem_ = std::filesystem::temp_directory_path() / ("fxplorer-fuzz-" + std::to_string(getpid()));
  std::filesystem::path png_ = stem_.string() + ".png", exr_ = stem_.string() + ".exr";
};

}  // namespace

void check_graph_text(std::string_view text) {
  Graph graph;
  try {
    graph = parse_graph(text, "fuzz.json", library());
  } catch (const InputError&) {
    return;
  }
  const std::string saved = serialize_graph(graph);
  try {
    if (serialize_graph(parse_graph(saved, "saved.json", library())) != saved)
      throw FuzzFinding("saving is not stable: a saved graph reloads to different bytes");
  } catch (const InputError& e) {
    throw FuzzFinding("the loader refuses the file it saved: " + first_problem(e));
  }
  for (const ShaderVariant& v : kShaderVariants) {
    GeneratedShader shader;
    try {
      shader = generate_shader(graph, library(), {v.target, v.bake});
    } catch (const InputError&) {
      continue;
    }
    const ValidationResult result = validate_generated(shader, v.dialect);
    // A code node's body is the graph author's GLSL (docs/code-node.md): an error in it is the
    // author's, reported at its body line; an error anywhere else is the generator's.
    const bool in_code_bodies = std::all_of(result.errors.begin(), result.errors.end(), [&](const ShaderMessage& e) {
      const GeneratedShader::LineOrigin* origin = shader.origin_of_line(e.line);
      return origin && origin->code_body;
    });
    if (!result.ok && !(has_code_node(graph) && !result.errors.empty() && in_code_bodies))
      throw FuzzFinding(std::string("glslang refuses the ") + v.name + " shader of a graph the loader accepts: " +
                        (result.errors.empty() ? result.log : result.errors.front().message));
  }
}

void check_node_file_text(std::string_view text) {
  try {
    if (is_node_file(text)) (void)parse_node_file(text, "fuzz.glsl");
  } catch (const InputError&) {
  }
}

void check_paste_text(std::string_view text) {
  static const Graph base = parse_graph(kPasteBase, "base.json", library());
  editor::EditorDocument doc(library(), base);
  const std::string before = serialize_graph(doc.graph());
  auto refused = [&] {
    if (serialize_graph(doc.graph()) != before) throw FuzzFinding("a refused paste changed the graph");
  };
  try {
    doc.apply(editor::Paste{std::string(text)});
  } catch (const std::invalid_argument&) {
    return refused();
  } catch (const InputError&) {
    return refused();
  }
  const std::vector<Diagnostic> problems = validate_graph(doc.graph(), library(), "pasted.json");
  if (!problems.empty())
    throw FuzzFinding("a paste was accepted into a graph that does not validate: " + problems.front().to_string());
  try {
    (void)parse_graph(serialize_graph(doc.graph()), "pasted.json", library());
  } catch (const InputError& e) {
    throw FuzzFinding("the loader refuses the graph a paste made, once saved: " + first_problem(e));
  }
  doc.undo();
  if (serialize_graph(doc.graph()) != before) throw FuzzFinding("undo after a paste does not restore the graph");
}

void check_image_bytes(std::string_view bytes) {
  static ScratchFile scratch;
  const std::filesystem::path& path = scratch.write(bytes);
  // As `render` and `extract` do: only PNG and EXR files are read for a graph.
  if (!looks_like_image_file(path)) return;
  std::optional<std::string> graph;
  try {
    graph = read_embedded_graph(path);
  } catch (const std::runtime_error&) {
    return;
  }
  // The loader on what came out; what it accepts is fuzz_graph's business (glslang would cost
  // this harness most of its speed).
  if (graph) {
    try {
      (void)parse_graph(*graph, path.string(), library());
    } catch (const InputError&) {
    }
    // What extract writes: refused with InputError only, else the same JSON without a byte a
    // terminal acts on.
    std::string extracted;
    try {
      extracted = checked_extracted_graph(*graph, path.string());
    } catch (const InputError&) {
      return;
    }
    for (size_t i = 0; i < extracted.size(); ++i) {
      const auto c = static_cast<unsigned char>(extracted[i]);
      const bool c1 = c == 0xc2 && i + 1 < extracted.size() && static_cast<unsigned char>(extracted[i + 1]) >= 0x80 &&
                      static_cast<unsigned char>(extracted[i + 1]) <= 0x9f;
      if ((c < 0x20 && c != '\n' && c != '\t') || c == 0x7f || c1)
        throw FuzzFinding("extract would write control byte " + std::to_string(c) + " at " + std::to_string(i));
    }
    if (parse_json_bounded(extracted, "extracted") != parse_json_bounded(*graph, "embedded"))
      throw FuzzFinding("extract would write other JSON than the image carries");
  }
}

namespace {

// A node type of `library` with output `type` and no required input: what feeds a group's
// required input of that type in check_group_file_text.
const NodeDef* source_of(const NodeLibrary& library, PortType type) {
  for (const NodeDef* def : library.all())
    if (def->output == type && !def->group && !def->name.empty() &&
        std::none_of(def->inputs.begin(), def->inputs.end(), [](const PortDef& p) { return !p.optional; }))
      return def;
  return nullptr;
}

// A node type with an sdf output whose one required input takes `type` (a fold: iterate-like
// consumers), to bring a group of another output type to the render node.
const NodeDef* consumer_of(const NodeLibrary& library, PortType type, std::string& port) {
  for (const NodeDef* def : library.all()) {
    if (def->output != PortType::Sdf || def->group) continue;
    const PortDef* required = nullptr;
    int count = 0;
    for (const PortDef& p : def->inputs)
      if (!p.optional) {
        required = &p;
        ++count;
      }
    if (count == 1 && required->type == type) {
      port = required->name;
      return def;
    }
  }
  return nullptr;
}

// `code`: the graph holds a code node (a group file may too): an error in its body is the
// author's (docs/code-node.md).
void generate_and_validate(const Graph& graph, const NodeLibrary& lib, const std::string& what, bool code = false) {
  if (!validate_graph(graph, lib).empty()) return;
  GeneratedShader shader;
  try {
    shader = generate_shader(graph, lib, {Target::Glsl, false});
  } catch (const InputError&) {
    return;
  }
  const ValidationResult result = validate_generated(shader, GlslDialect::Desktop450);
  if (!result.ok && !code && !has_code_node(graph))
    throw FuzzFinding("glslang refuses the shader of " + what + ": " +
                      (result.errors.empty() ? result.log : result.errors.front().message));
}

}  // namespace

void check_group_file_text(std::string_view text) {
  NodeLibrary lib = library();
  std::vector<Diagnostic> problems;
  lib.add_group_files({{"fuzz.json", std::string(text)}}, problems);
  const NodeDef* def = nullptr;
  for (const NodeDef* d : lib.all())
    if (d->group && d->source_path == "fuzz.json") def = d;
  Graph ball = parse_graph(kPasteBase, "base.json", library());
  const bool code = def && has_code_node(def->group->graph);
  generate_and_validate(ball, lib, "a graph with a sphere, beside the group file", code);
  if (!def) return;
  const std::string again = group_hash(parse_group_file(serialize_group_file(*def->group), "saved.json"));
  if (again != def->group_hash) throw FuzzFinding("a saved group file reloads with another content hash");
  // The group by name, fed what it requires, into the render node (through a consumer when its
  // output is not an sdf).
  Graph g;
  g.output = "render";
  Node group_node{"grp", def->name, {}, {0, 0}};
  group_node.group_hash = def->group_hash;
  g.nodes.push_back(group_node);
  for (const PortDef& in : def->inputs) {
    if (in.optional) continue;
    const NodeDef* feed = in.type == PortType::None ? nullptr : source_of(lib, in.type);
    if (!feed) return;  // nothing in the library can feed it alone
    g.nodes.push_back({"feed_" + in.name, feed->name, {}, {0, 0}});
    g.links.push_back({{"feed_" + in.name, "out"}, {"grp", in.name}});
  }
  std::string from = "grp";
  if (def->output != PortType::Sdf) {
    std::string port;
    const NodeDef* consumer = def->output == PortType::None ? nullptr : consumer_of(lib, def->output, port);
    if (!consumer) return;
    g.nodes.push_back({"use", consumer->name, {}, {0, 0}});
    g.links.push_back({{"grp", "out"}, {"use", port}});
    from = "use";
  }
  g.nodes.push_back({"render", "render", {}, {0, 0}});
  g.links.push_back({{from, "out"}, {"render", "scene"}});
  generate_and_validate(g, lib, "a graph using the group '" + def->name + "'", has_code_node(def->group->graph));
}

void check_by_harness(std::string_view harness, std::string_view input) {
  if (harness == "graph") return check_graph_text(input);
  if (harness == "node_file") return check_node_file_text(input);
  if (harness == "paste") return check_paste_text(input);
  if (harness == "image") return check_image_bytes(input);
  if (harness == "group") return check_group_file_text(input);
  throw std::invalid_argument("no fuzz harness named '" + std::string(harness) + "'");
}

}  // namespace fx::fuzz
