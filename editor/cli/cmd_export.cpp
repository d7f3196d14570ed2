// SPDX-License-Identifier: MIT
// fxplorer export: one self-contained HTML page that plays a graph in WebGL2 (docs/web-export.md).
// The page is editor/web/page_template.html with three markers filled: the title, the graph
// (canonical JSON, what `fxplorer extract page.html` gives back) and the config (the "webgl2"
// target's shader, its param table, the exposed params, the size and sample count).
#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "commands.h"
#include "fx/code_node.h"
#include "fx/codegen.h"
#include "fx/glsl_validator.h"
#include "fx/graph_io.h"
#include "web/web_page.h"

namespace fx::cli {

namespace {

constexpr std::string_view kTitleMarker = "@FX_TITLE@";
constexpr std::string_view kGraphMarker = "@FX_GRAPH@";
constexpr std::string_view kConfigMarker = "@FX_CONFIG@";
constexpr std::string_view kGraphBlock = "<script type=\"application/json\" id=\"fxplorer-graph\">\n";
// A WebGL2 canvas and its float targets past this are beyond what browsers allocate reliably.
constexpr int kMaxPageSide = 4096;
constexpr int kMaxPageSamples = 1 << 16;

struct ExportOptions {
  std::string file;
  std::string output;
  std::string size = "640x360";
  int samples = 256;
};

std::string replace_all(std::string text, std::string_view from, std::string_view to) {
  for (size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
    text.replace(at, from.size(), to);
  return text;
}

std::string html_text(std::string_view text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::pair<int, int> page_size(const std::string& text) {
  const size_t x = text.find_first_of("xX");
  int w = 0, h = 0;
  try {
    size_t used_w = 0, used_h = 0;
    if (x == std::string::npos) throw std::invalid_argument(text);
    w = std::stoi(text.substr(0, x), &used_w);
    h = std::stoi(text.substr(x + 1), &used_h);
    if (used_w != x || used_h != text.size() - x - 1) throw std::invalid_argument(text);
  } catch (const std::exception&) {
    bad_input("", "--size " + text + ": expected WIDTHxHEIGHT, e.g. 640x360");
  }
  if (w < 1 || h < 1 || w > kMaxPageSide || h > kMaxPageSide)
    bad_input("", "--size " + text + ": each side must be 1 to " + std::to_string(kMaxPageSide) + " pixels");
  return {w, h};
}

[[noreturn]] void bad_exposed(const std::string& file, const std::string& node, size_t index,
                              const std::string& message) {
  throw InputError({{file, 0, 0, node, "/exposed/" + std::to_string(index), message, DiagnosticKind::UnknownParam}});
}

// The page shows the picture at time 0: each animated param's uniform starts at its track's value.
void apply_tracks_at_time_zero(const Graph& graph, GeneratedShader& shader) {
  if (!graph.animation) return;
  for (const AnimationTrack& track : graph.animation->tracks)
    for (ParamSlot& slot : shader.params)
      if (slot.node_id == track.node && slot.param == track.param)
        slot.value = evaluate_track(track, slot.type, graph.animation->wrap_time(0.0));
}

// The author's "exposed" list; without one, the shape's knobs: every param of the sdf and fold
// nodes the output reaches, and the output's exposure (colours, lights and march settings are
// many and rarely what a visitor wants to turn; the camera is the orbit's).
std::vector<std::string> exposed_params(const Graph& graph, const GeneratedShader& shader, const NodeLibrary& library,
                                        const std::string& file) {
  auto output_of = [&](const std::string& id) {
    const Node* n = graph.find(id);
    const NodeDef* def = n ? definition_of(*n, library) : nullptr;  // a code node carries its own
    return def ? def->output : PortType::None;
  };
  std::vector<std::string> out;
  if (graph.exposed.empty()) {
    for (const ParamSlot& p : shader.params) {
      const PortType type = output_of(p.node_id);
      if (type == PortType::Sdf || type == PortType::Fold || (type == PortType::None && p.param == "exposure"))
        out.push_back(p.node_id + "." + p.param);
    }
    return out;
  }
  for (size_t i = 0; i < graph.exposed.size(); ++i) {
    const std::string& name = graph.exposed[i];
    const std::string node = name.substr(0, name.find('.'));
    const std::string param = name.substr(node.size() + 1);
    const bool driven = std::any_of(graph.links.begin(), graph.links.end(),
                                    [&](const Link& l) { return l.to.node == node && l.to.port == param; });
    if (driven) bad_exposed(file, node, i, "exposes " + name + ", but a link drives it: it has no value to slide");
    if (!shader.find_param(node, param))
      bad_exposed(file, node, i, "exposes " + name + ", but node '" + node + "' does not reach the output");
    out.push_back(name);
  }
  return out;
}

nlohmann::ordered_json page_config(const Graph& graph, const GeneratedShader& shader, const NodeLibrary& library,
                                   const std::vector<std::string>& exposed, int width, int height, int samples) {
  nlohmann::ordered_json params = nlohmann::ordered_json::array();
  nlohmann::ordered_json camera = nullptr;
  for (const ParamSlot& p : shader.params) {
    const Node* node = graph.find(p.node_id);
    const NodeDef* def = node ? definition_of(*node, library) : nullptr;
    const ParamDef* pd = def ? def->find_param(p.param) : nullptr;
    nlohmann::ordered_json j;
    j["uniform"] = p.uniform;
    j["node"] = p.node_id;
    j["param"] = p.param;
    j["type"] = std::string(param_type_name(p.type));
    j["value"] = p.value;
    // A slider spans the soft range where the node has one: the hard range may be far wider.
    const bool soft = pd && pd->has_soft_range;
    j["has_range"] = p.has_range || soft;
    j["min"] = soft ? pd->soft_min : p.min;
    j["max"] = soft ? pd->soft_max : p.max;
    j["options"] = pd ? pd->options : std::vector<std::string>{};
    j["doc"] = pd ? pd->doc : "";
    params.push_back(std::move(j));
    if (def && def->output == PortType::None && p.param == "camera_position" &&
        shader.find_param(p.node_id, "camera_target"))
      camera = {{"position", p.node_id + ".camera_position"}, {"target", p.node_id + ".camera_target"}};
  }
  nlohmann::ordered_json config;
  config["width"] = width;
  config["height"] = height;
  config["samples"] = samples;
  config["exposed"] = exposed;
  config["camera"] = camera;
  config["params"] = std::move(params);
  config["shader"] = shader.source;
  return config;
}

// One pass over the template, so no inserted text is ever searched for a marker.
std::string fill_template(const std::string& title, const std::string& graph_json, const std::string& config_json) {
  const std::string_view page = web_page_template();
  const std::pair<std::string_view, std::string> fills[] = {
      {kTitleMarker, html_text(title)}, {kGraphMarker, graph_json}, {kConfigMarker, config_json}};
  for (const auto& [marker, _] : fills)
    if (page.find(marker) == std::string_view::npos)
      throw std::logic_error("the page template lacks " + std::string(marker));
  std::string out;
  for (size_t at = 0; at < page.size();) {
    size_t next = page.size();
    const std::pair<std::string_view, std::string>* fill = nullptr;
    for (const auto& f : fills)
      if (size_t k = page.find(f.first, at); k < next) next = k, fill = &f;
    out.append(page.substr(at, next - at));
    if (!fill) break;
    out += fill->second;
    at = next + fill->first.size();
  }
  return out;
}

int export_command(const ExportOptions& o, const GlobalOptions& global) {
  check_output_writable(o.output);
  const auto [width, height] = page_size(o.size);
  if (o.samples < 1 || o.samples > kMaxPageSamples)
    bad_input("", "--samples " + std::to_string(o.samples) + ": expected 1 to " + std::to_string(kMaxPageSamples));
  NodeLibrary library = load_node_library(global);
  const Graph graph = load_graph_file(o.file, library);
  GeneratedShader shader = naming_file(o.file, [&] { return generate_shader(graph, library, {Target::Web, false}); });
  const ValidationResult result = validate_generated(shader);
  if (!result.ok) throw InputError(shader_error_diagnostics(shader, result, o.file));
  apply_tracks_at_time_zero(graph, shader);
  const std::vector<std::string> exposed = exposed_params(graph, shader, library, o.file);
  const nlohmann::ordered_json config = page_config(graph, shader, library, exposed, width, height, o.samples);
  // The graph block ends with its own newline (serialize_graph's), the template adds none.
  std::string graph_json = serialize_graph(graph);
  graph_json.pop_back();
  const std::string title = graph.title.empty() ? "fxplorer" : graph.title;
  write_output(o.output,
               fill_template(title, script_safe_json(graph_json),
                             script_safe_json(config.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace))));
  return kExitOk;
}

}  // namespace

std::string script_safe_json(std::string_view json) {
  return replace_all(replace_all(std::string(json), "</", "<\\/"), "<!--", "<\\u0021--");
}

std::optional<std::string> graph_from_page(std::string_view html) {
  const size_t open = html.find(kGraphBlock);
  if (open == std::string_view::npos) return std::nullopt;
  const size_t begin = open + kGraphBlock.size();
  const size_t end = html.find("\n</script>", begin);
  if (end == std::string_view::npos) return std::nullopt;
  std::string json(html.substr(begin, end - begin));
  return replace_all(replace_all(std::move(json), "<\\u0021", "<!"), "<\\/", "</") + "\n";
}

std::optional<std::string> graph_from_page_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in && !in.eof()) bad_input(path, "cannot read the page", DiagnosticKind::Io);
  return graph_from_page(text.str());
}

bool looks_like_html_file(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext == ".html" || ext == ".htm";
}

void register_export(CLI::App& app, const GlobalOptions& global, CommandBody& run) {
  auto options = std::make_shared<ExportOptions>();
  CLI::App* cmd = app.add_subcommand(
      "export", "Write one self-contained HTML page that renders a graph in WebGL2 (orbit, sliders, graph inside)");
  cmd->add_option("graph", options->file, "Graph file")->required()->type_name("GRAPH.json");
  cmd->add_option("-o,--output", options->output, "Page to write")->required()->type_name("PAGE.html");
  cmd->add_option("--size", options->size, "Canvas size in pixels")->type_name("WxH")->capture_default_str();
  cmd->add_option("--samples", options->samples, "Samples the page accumulates (#samples=N in its URL overrides)")
      ->capture_default_str();
  cmd->callback([&run, &global, options] { run = [&global, options] { return export_command(*options, global); }; });
}

}  // namespace fx::cli
