// generate_shader: the passes in order (codegen_passes.h), and GeneratedShader's look-ups.
#include "fx/codegen.h"
#include "fx/codegen_passes.h"

namespace fx {

GeneratedShader generate_shader(const Graph& graph, const NodeLibrary& library, const CodegenOptions& options) {
  passes::GraphIndex index = passes::index_graph(graph, library);
  std::vector<bool> reachable = passes::reachable_from_output(index);
  passes::type_check(index, reachable);
  std::vector<int> order = passes::schedule(index, reachable);
  std::vector<std::string> names = passes::assign_names(index, order);
  return passes::emit(index, order, names, library, options);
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
