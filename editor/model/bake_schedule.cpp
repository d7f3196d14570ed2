// SPDX-License-Identifier: MIT
#include "model/bake_schedule.h"

#include <algorithm>
#include <utility>

#include "fx/code_node.h"
#include "fx/codegen_targets.h"
#include "fx/group.h"
#include "model/editor_document.h"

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

std::string moved_fast_constant(const Graph& graph, const NodeLibrary& library,
                                const std::vector<ParamSlot>& fast_constants) {
  for (const ParamSlot& slot : fast_constants) {
    const Node* node = graph.find(slot.node_id);
    const NodeDef* def = node ? node_def_of(*node, library) : nullptr;  // a group's exposed params too
    const ParamDef* p = def ? def->find_param(slot.param) : nullptr;
    if (p == nullptr) continue;
    const std::string key = slot.node_id + "." + slot.param;
    if (value_components(param_value(*node, *p), p->options) != slot.value) return key;
    if (graph.animation)
      for (const AnimationTrack& t : graph.animation->tracks)
        if (t.node == slot.node_id && t.param == slot.param) return key;
  }
  return {};
}

ProgramValues program_values(const Graph& graph) {
  ProgramValues out;
  for (const Node& n : graph.nodes) {
    for (const auto& [name, value] : n.params)
      if (n.id != graph.output || !is_moving_camera_param(name)) out.params[n.id + "." + name] = value;
    out.definitions.push_back(n.group.get());
    out.definitions.push_back(n.code.get());
  }
  if (graph.animation)
    for (const AnimationTrack& t : graph.animation->tracks) out.animated.insert(t.node + "." + t.param);
  return out;
}

namespace {

// The one node the inspector shows (a selection of one) and its definition, or nulls.
std::pair<const Node*, const NodeDef*> inspected(const Graph& graph, const NodeLibrary& library,
                                                 const std::set<std::string>& selection) {
  if (selection.size() != 1) return {nullptr, nullptr};
  const Node* node = graph.find(*selection.begin());
  const NodeDef* def = node ? node_def_of(*node, library) : nullptr;
  return {def ? node : nullptr, def};
}

// A link drives the param: the inspector shows no widget for it.
bool driven(const Graph& graph, const Node& node, const ParamDef& p) {
  return std::any_of(graph.links.begin(), graph.links.end(),
                     [&](const Link& l) { return l.to.node == node.id && l.to.port == p.name; });
}

}  // namespace

std::vector<std::set<std::string>> drag_hints(const Graph& graph, const NodeLibrary& library,
                                              const std::set<std::string>& selection, size_t max) {
  std::vector<std::set<std::string>> out;
  const auto [node, def] = inspected(graph, library, selection);
  if (def == nullptr) return out;
  for (const ParamDef& p : def->params) {
    if (out.size() >= max) break;
    if (p.type == ParamType::Enum || p.type == ParamType::Bool) continue;      // a combo or a click, not a drag
    if (node->id == graph.output && is_moving_camera_param(p.name)) continue;  // a uniform in every program
    if (!driven(graph, *node, p)) out.push_back({node->id + "." + p.name});
  }
  return out;
}

std::vector<EnumHint> enum_hints(const Graph& graph, const NodeLibrary& library, const std::set<std::string>& selection,
                                 size_t max) {
  std::vector<EnumHint> out;
  const auto [node, def] = inspected(graph, library, selection);
  if (def == nullptr) return out;
  for (const ParamDef& p : def->params) {
    if (p.type != ParamType::Enum || driven(graph, *node, p)) continue;
    auto it = node->params.find(p.name);
    const Value current = it == node->params.end() ? p.default_value : it->second;
    for (const std::string& option : p.options) {
      if (out.size() >= max) return out;
      if (Value(option) != current) out.push_back({node->id, p.name, Value(option)});
    }
  }
  return out;
}

std::optional<std::set<std::string>> changed_params(const ProgramValues& before, const ProgramValues& after) {
  if (before.animated != after.animated || before.definitions != after.definitions) return std::nullopt;
  std::set<std::string> out;
  for (const auto& [key, value] : before.params)
    if (auto it = after.params.find(key); it == after.params.end() || it->second != value) out.insert(key);
  for (const auto& kv : after.params)
    if (!before.params.count(kv.first)) out.insert(kv.first);
  return out;
}

bool BakeSchedule::serves(const Spec& spec) const {
  if (spec.generation != generation_) return false;
  const auto changed = changed_params(spec.values, values_);
  return changed && std::includes(spec.live.begin(), spec.live.end(), changed->begin(), changed->end());
}

bool BakeSchedule::graph_changed(double now, ProgramValues values) {
  ++generation_;
  values_ = std::move(values);
  changed_at_ = now;
  failed_ = drag_failed_ = false;
  warm_.clear();  // of another topology
  last_edit_.reset();
  drag_wanted_.reset();
  dragging_ = false;
  const bool was_specialised = active_ != Program::Uniform;
  active_ = Program::Uniform;
  active_spec_ = {};
  if (was_specialised) ++counts_.back_to_uniform;
  return was_specialised;
}

bool BakeSchedule::params_changed(double now, ProgramValues values) {
  const auto changed = changed_params(values_, values);
  if (!changed) return graph_changed(now, std::move(values));
  if (changed->empty()) return false;  // an edit that set the value it had: nothing to redraw
  values_ = std::move(values);
  changed_at_ = now;
  failed_ = false;
  // A slider moves in every frame of a drag; a click or an undo changes a set once.
  dragging_ = last_edit_ == changed && now - last_edit_at_ < still_seconds_;
  if (dragging_) drag_wanted_ = changed;
  else drag_wanted_.reset();
  last_edit_ = changed;
  last_edit_at_ = now;
  if (active_ == Program::Uniform || serves(active_spec_)) return false;
  active_ = Program::Uniform;
  active_spec_ = {};
  ++counts_.back_to_uniform;
  return true;
}

BakeSchedule::Spec BakeSchedule::request(std::set<std::string> live) {
  ++counts_.started;
  if (!live.empty()) ++counts_.drag_started;
  return {++next_ticket_, generation_, std::move(live), values_};
}

const BakeSchedule::Spec* BakeSchedule::warm_for(const std::set<std::string>& live) const {
  for (const Spec& spec : warm_)
    if (spec.live == live && serves(spec)) return &spec;
  return nullptr;
}

bool BakeSchedule::has_warm(const std::set<std::string>& live) const { return warm_for(live) != nullptr; }

bool BakeSchedule::settled(double now) const {
  if (in_flight_ || now - changed_at_ < still_seconds_ || !(failed_ || active_ == Program::Baked)) return false;
  return drag_failed_ || std::all_of(hints_.begin(), hints_.end(), [&](const auto& h) { return has_warm(h); });
}

void BakeSchedule::take_warm(const std::set<std::string>& live) {
  const Spec* spec = warm_for(live);
  if (spec == nullptr) return;
  active_ = Program::Drag;
  active_spec_ = *spec;
  ++counts_.warm_taken;
  ++counts_.swapped_in;
  ++counts_.drag_swapped_in;
}

void BakeSchedule::take_cached_bake() {
  active_ = Program::Baked;
  active_spec_ = {0, generation_, {}, values_};
  failed_ = false;
  // A bake or drag program in flight would take its place when it finishes: stale. A warm one
  // is still of use.
  if (in_flight_ && !in_flight_->warm) in_flight_->generation = -1;
  ++counts_.swapped_in;
  ++counts_.cached_bakes;
}

std::optional<BakeSchedule::Request> BakeSchedule::start(double now) {
  if (in_flight_) return std::nullopt;
  if (now - changed_at_ >= still_seconds_) {
    drag_wanted_.reset();
    if (!failed_ && active_ != Program::Baked) {
      in_flight_ = request({});
    } else {
      // Still and baked: warm the next hinted drag program that no kept one serves.
      if (drag_failed_) return std::nullopt;
      auto next = std::find_if(hints_.begin(), hints_.end(), [&](const auto& h) { return !has_warm(h); });
      if (next == hints_.end()) return std::nullopt;
      in_flight_ = {++next_ticket_, generation_, *next, values_, true};
      ++counts_.warm_started;
    }
  } else {
    if (!drag_wanted_ || drag_failed_) return std::nullopt;
    std::set<std::string> live = std::move(*drag_wanted_);
    drag_wanted_.reset();
    if (active_ == Program::Drag &&
        std::includes(active_spec_.live.begin(), active_spec_.live.end(), live.begin(), live.end()))
      return std::nullopt;  // the drag program drawn has them as uniforms already
    in_flight_ = request(std::move(live));
  }
  return Request{in_flight_->ticket, in_flight_->live, in_flight_->warm};
}

bool BakeSchedule::warm_finished(long ticket, bool ok) {
  if (!in_flight_ || in_flight_->ticket != ticket) return false;
  Spec spec = std::move(*in_flight_);
  in_flight_.reset();
  if (!ok) {
    if (spec.generation == generation_) drag_failed_ = true;
    ++counts_.failed;
    return false;
  }
  if (!serves(spec)) {
    ++counts_.stale;
    return false;
  }
  // One kept per set: a newer one (made after the values moved) replaces the older.
  std::erase_if(warm_, [&](const Spec& s) { return s.live == spec.live; });
  warm_.push_back(std::move(spec));
  ++counts_.warm_kept;
  return true;
}

bool BakeSchedule::finished(long ticket, bool ok) {
  if (!in_flight_ || in_flight_->ticket != ticket) {
    ++counts_.stale;
    return false;
  }
  Spec spec = std::move(*in_flight_);
  in_flight_.reset();
  if (!ok) {
    // No retry loop: a bake again only after an edit, a drag program after a topology change.
    if (spec.live.empty() && spec.generation == generation_ && spec.values == values_) failed_ = true;
    if (!spec.live.empty() && spec.generation == generation_) drag_failed_ = true;
    ++counts_.failed;
    return false;
  }
  if (!serves(spec)) {
    ++counts_.stale;
    return false;
  }
  active_ = spec.live.empty() ? Program::Baked : Program::Drag;
  ++counts_.swapped_in;
  if (active_ == Program::Drag) ++counts_.drag_swapped_in;
  active_spec_ = std::move(spec);
  return true;
}

}  // namespace fx::editor
