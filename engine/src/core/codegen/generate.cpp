// SPDX-License-Identifier: MIT
// generate_shader: the passes in order (codegen_passes.h), and GeneratedShader's look-ups.
#include "fx/codegen.h"
#include "fx/codegen_passes.h"
#include "fx/graph_validation.h"

#include <tuple>

namespace fx {

namespace {

GeneratedShader run_passes(const passes::GraphIndex& index, const NodeLibrary& library, const CodegenOptions& options) {
  std::vector<bool> reachable = passes::reachable_from_output(index);
  passes::type_check(index, reachable);
  std::vector<int> order = passes::schedule(index, reachable);
  std::vector<std::string> names = passes::assign_names(index, order);
  return passes::emit(index, order, names, library, options);
}

}  // namespace

GeneratedShader generate_shader(const Graph& graph, const NodeLibrary& library, const CodegenOptions& options) {
  if (!passes::has_groups(graph, library)) return run_passes(passes::index_graph(graph, library), library, options);
  // Groups: the graph as written is validated (inner problems named by path), then flattened.
  size_t omitted = 0;
  auto problems = validate_graph(graph, library, "", &omitted);
  if (!problems.empty()) throw InputError(std::move(problems), omitted);
  passes::FlatGraph flat = passes::flatten_groups(graph, library);
  // A live exposed param keeps the inner param it sets a uniform (an inner one named by its
  // flat path, "box/fold", is already the flat graph's name).
  CodegenOptions flat_options = options;
  for (const auto& [inner, outer] : flat.exposed)
    if (options.live_params.count(outer)) flat_options.live_params.insert(inner);
  GeneratedShader shader;
  try {
    shader = run_passes(passes::index_valid_graph(flat.graph, library), library, flat_options);
  } catch (const InputError& e) {
    // Later passes point at flat nodes (/nodes/K): point at them in the file instead.
    std::vector<Diagnostic> moved = e.diagnostics();
    for (Diagnostic& d : moved)
      if (d.pointer.starts_with("/nodes/")) {
        size_t end = d.pointer.find('/', 7);
        size_t k = std::stoul(d.pointer.substr(7, end - 7));
        if (k < flat.pointers.size())
          d.pointer = flat.pointers[k] + (end == std::string::npos ? "" : d.pointer.substr(end));
      }
    throw InputError(std::move(moved), e.omitted());
  }
  // An exposed param's uniform is set through the group node's param, as the editor shows it.
  for (auto* slots : {&shader.params, &shader.fast_constants})
    for (ParamSlot& slot : *slots)
      if (auto it = flat.exposed.find({slot.node_id, slot.param}); it != flat.exposed.end())
        std::tie(slot.node_id, slot.param) = it->second;
  return shader;
}

const ParamSlot* GeneratedShader::find_param(std::string_view node_id, std::string_view param) const {
  for (const auto& p : params)
    if (p.node_id == node_id && p.param == param) return &p;
  return nullptr;
}

const GeneratedShader::LineOrigin* GeneratedShader::origin_of_line(int line) const {
  if (line < 1 || line > static_cast<int>(line_origins.size())) return nullptr;
  return &line_origins[line - 1];
}

const std::string& GeneratedShader::node_at_line(int line) const {
  static const std::string none;
  const LineOrigin* o = origin_of_line(line);
  return o ? o->node_id : none;
}

}  // namespace fx
