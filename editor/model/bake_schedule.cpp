#include "model/bake_schedule.h"

#include "fx/code_node.h"

namespace fx::editor {

std::map<std::string, Value> enum_choices(const Graph& graph, const NodeLibrary& library) {
  std::map<std::string, Value> out;
  for (const Node& node : graph.nodes) {
    const NodeDef* def = definition_of(node, library);  // a code node's own enums too
    if (def == nullptr) continue;
    for (const ParamDef& p : def->params) {
      if (p.type != ParamType::Enum) continue;
      auto it = node.params.find(p.name);
      out[node.id + "." + p.name] = it == node.params.end() ? p.default_value : it->second;
    }
  }
  return out;
}

bool BakeSchedule::graph_changed(double now) {
  ++generation_;
  changed_at_ = now;
  failed_ = false;
  const bool was_baked = active_ == Program::Baked;
  active_ = Program::Uniform;
  if (was_baked) ++counts_.back_to_uniform;
  return was_baked;
}

std::optional<long> BakeSchedule::start(double now) {
  if (in_flight_ || failed_ || active_ == Program::Baked || now - changed_at_ < still_seconds_) return std::nullopt;
  in_flight_ = generation_;
  ++counts_.started;
  return in_flight_;
}

bool BakeSchedule::finished(long ticket, bool ok) {
  if (in_flight_ == ticket) in_flight_.reset();
  if (ticket != generation_) {
    ++counts_.stale;
    return false;
  }
  if (!ok) {
    failed_ = true;
    ++counts_.failed;
    return false;
  }
  active_ = Program::Baked;
  ++counts_.swapped_in;
  return true;
}

}  // namespace fx::editor
