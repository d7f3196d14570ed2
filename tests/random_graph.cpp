// SPDX-License-Identifier: MIT
#include "random_graph.h"

#include "model/editor_document.h"  // param_port_type: which value ports drive a param

#include <algorithm>
#include <cmath>
#include <deque>
#include <map>
#include <optional>
#include <random>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace fx::test {
namespace {

class Dice {
 public:
  explicit Dice(std::uint64_t seed) : engine_(seed) {}
  // Uniform in [0, 1) from the top 53 bits, the same on every standard library.
  double unit() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  bool chance(double p) { return unit() < p; }
  size_t index(size_t n) { return static_cast<size_t>(unit() * static_cast<double>(n)); }
  template <class T>
  const T& pick(const std::vector<T>& items) {
    return items.at(index(items.size()));
  }

 private:
  std::mt19937_64 engine_;
};

// A number in the param's range: an end one time in ten, else uniform (rounded for ints).
double random_component(Dice& dice, const ParamDef& def) {
  const double lo = def.has_range ? def.min : -10.0;
  double hi = def.has_range ? def.max : 10.0;
  // Loop counts up to 64: a count runs the same code 250 times as 64 (the nodes allow what
  // Mandelbulber2's scenes use), only slower, and every graph here is drawn.
  if (def.type == ParamType::Int && def.name.find("iteration") != std::string::npos) hi = std::min(hi, 64.0);
  double x = dice.chance(0.1) ? (dice.chance(0.5) ? lo : hi) : lo + (hi - lo) * dice.unit();
  if (def.type == ParamType::Int) x = std::clamp(std::round(x), std::ceil(lo), std::floor(hi));
  return x;
}

Value random_value(Dice& dice, const ParamDef& def) {
  switch (def.type) {
    case ParamType::Bool: return dice.chance(0.5);
    case ParamType::Enum: return dice.pick(def.options);
    case ParamType::Float:
    case ParamType::Int: return random_component(dice, def);
    default: {
      std::vector<double> v(static_cast<size_t>(component_count(def.type)));
      for (double& c : v) c = random_component(dice, def);
      return v;
    }
  }
}

struct Builder {
  const NodeLibrary& library;
  const RandomGraphShape& shape;
  Dice dice;
  Graph graph;
  std::vector<const NodeDef*> defs;     // defs[i] is graph.nodes[i]'s type
  std::vector<std::set<size_t>> feeds;  // feeds[i]: the nodes i depends on, transitively
  std::map<PortType, std::vector<const NodeDef*>> by_output, leaves_by_output;

  struct Input {
    size_t node;
    std::string port;
    PortType type;
    bool required;
  };
  std::deque<Input> pending;

  Builder(const NodeLibrary& lib, std::uint64_t seed, const RandomGraphShape& s) : library(lib), shape(s), dice(seed) {
    for (const NodeDef* def : library.all()) {
      if (def->output == PortType::None) continue;
      by_output[def->output].push_back(def);
      bool leaf = true;
      for (const PortDef& in : def->inputs) leaf = leaf && in.optional;
      if (leaf) leaves_by_output[def->output].push_back(def);
    }
  }

  bool room() const { return static_cast<int>(graph.nodes.size()) < shape.max_nodes; }

  size_t add_node(const NodeDef& def) {
    Node node;
    node.id = def.name + std::to_string(graph.nodes.size());
    node.type = def.name;
    node.position = {std::round(dice.unit() * 2000.0 - 1000.0), std::round(dice.unit() * 2000.0 - 1000.0)};
    for (const ParamDef& p : def.params)
      if (dice.chance(shape.set_param_chance)) node.params[p.name] = random_value(dice, p);
    const size_t index = graph.nodes.size();
    graph.nodes.push_back(std::move(node));
    defs.push_back(&def);
    feeds.emplace_back();
    for (const PortDef& in : def.inputs)
      if (!in.optional || dice.chance(shape.optional_input_chance))
        pending.push_back({index, in.name, in.type, !in.optional});
    for (const ParamDef& p : def.params)
      if (auto type = editor::param_port_type(p); type && dice.chance(shape.param_link_chance))
        pending.push_back({index, p.name, *type, false});
    return index;
  }

  // from feeds into: everything that depends on `into` now depends on `from`'s closure too.
  void link(size_t from, const Input& into) {
    graph.links.push_back({{graph.nodes[from].id, "out"}, {graph.nodes[into.node].id, into.port}});
    std::set<size_t> gained = feeds[from];
    gained.insert(from);
    for (size_t i = 0; i < graph.nodes.size(); ++i)
      if (i == into.node || feeds[i].count(into.node)) feeds[i].insert(gained.begin(), gained.end());
  }

  void fill(const Input& in) {
    if (!in.required && !room()) return;
    std::vector<size_t> reusable;  // no cycle: the candidate must not depend on the consumer
    for (size_t i = 0; i < graph.nodes.size(); ++i)
      if (i != in.node && defs[i]->output == in.type && !feeds[i].count(in.node)) reusable.push_back(i);
    if (!reusable.empty() && dice.chance(shape.reuse_chance)) return link(dice.pick(reusable), in);
    const auto& choices = room() ? by_output[in.type] : leaves_by_output[in.type];
    if (choices.empty())
      throw std::logic_error("random_valid_graph: no node type with a " + std::string(port_type_name(in.type)) +
                             " output and no required inputs");
    link(add_node(*dice.pick(choices)), in);
  }

  Graph build(std::uint64_t seed) {
    const NodeDef* render = library.find("render");
    if (!render) throw std::logic_error("random_valid_graph: the library has no render node");
    graph.title = "random graph " + std::to_string(seed);
    graph.output = graph.nodes[add_node(*render)].id;
    while (!pending.empty()) {
      Input in = pending.front();
      pending.pop_front();
      fill(in);
    }
    if (dice.chance(shape.stray_node_chance)) {
      std::vector<const NodeDef*> leaves;
      for (const auto& [type, defs_of_type] : leaves_by_output)
        leaves.insert(leaves.end(), defs_of_type.begin(), defs_of_type.end());
      add_node(*dice.pick(leaves));
      pending.clear();  // a stray node's inputs stay open: the generator prunes it unchecked
    }
    return std::move(graph);
  }
};

}  // namespace

Graph random_valid_graph(const NodeLibrary& library, std::uint64_t seed, const RandomGraphShape& shape) {
  return Builder(library, seed, shape).build(seed);
}

}  // namespace fx::test
