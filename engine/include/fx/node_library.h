// SPDX-License-Identifier: MIT
#pragma once
// The node library: node definitions read from data files (nodes/<category>/<name>.glsl).
// See docs/node-format.md for the file format.
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "fx/diagnostics.h"
#include "fx/value.h"

namespace fx {

struct Group;  // fx/group.h

// A node or group file bigger than this is refused unread: the largest built-in is a few KiB, and
// a user folder can hold anything (a stray video renamed .glsl must not be read into memory whole).
inline constexpr std::uintmax_t kMaxNodeFileBytes = 1024 * 1024;

// The closed set of port types. Function-typed ports (sdf..effect) carry a GLSL function that
// the consuming node calls at a point of its choosing; value ports (float, vec3) drive params.
enum class PortType { Sdf, Fold, Color, Light, Effect, Float, Vec3, None };

std::string_view port_type_name(PortType t);
std::optional<PortType> port_type_from_name(std::string_view name);

struct PortDef {
  std::string name;
  PortType type = PortType::Sdf;
  bool optional = false;
  std::string default_function;  // GLSL function used when unconnected ("" = fx_none_<type>)
  std::string doc;
};

struct ParamDef {
  std::string name;
  ParamType type = ParamType::Float;
  Value default_value;
  double min = 0.0, max = 0.0;  // inclusive range, per component
  bool has_range = false;
  // The span an inspector slider covers when the hard range is far wider than useful values
  // ("soft_min"/"soft_max"); a typed value may still go to min/max.
  double soft_min = 0.0, soft_max = 0.0;
  bool has_soft_range = false;
  bool logarithmic = false;          // "scale": "log": the slider moves in ratios
  std::vector<std::string> options;  // enum options, in index order
  std::string doc;
  // "loop": true (int params): a loop count. Where it is baked, the code generator keeps it
  // opaque to the driver's compiler (the constant plus a zero it cannot see), so a constant
  // count does not unroll the loop: on llvmpipe the unrolled fold loops draw slower
  // (docs/node-format.md, "Loop counts"; docs/PERFORMANCE.md, round 5).
  bool loop = false;
  // "fast_values" (float, int and vector params): values at which the node's code is much
  // cheaper as a constant: a path it takes (the Mandelbulb's power 8, a bailout or angle of 0)
  // or arithmetic that folds away (an axis-aligned normal). The viewer's uniform program (target
  // glsl-live) makes a param at one of them a constant: a CPU rasteriser runs both sides of a
  // test on a uniform, so a uniform pays for the path it does not take (docs/node-format.md).
  // Each entry is one value's components.
  std::vector<std::vector<double>> fast_values;
};

struct NodeDef {
  std::string name;
  std::string category;
  std::string doc;
  PortType output = PortType::Sdf;
  std::vector<PortDef> inputs;
  std::vector<ParamDef> params;
  std::string library_glsl;   // emitted once per node type used
  std::string instance_glsl;  // body of each instance's function (global scope for sinks)
  std::string source_path;    // where the definition came from, for messages
  int library_line = 1;       // 1-based line of library_glsl in the file
  int instance_line = 1;      // 1-based line of instance_glsl in the file
  // sdf nodes: GLSL vec4 expression of the params and the inputs' bounds (@in.bound): a sphere
  // (centre, radius) holding the surface; "" = unbounded (codegen/bounds.cpp, node-format.md).
  std::string bound_glsl;
  // A library group (a group file, fx/group.h): the code generator flattens it; its content hash
  // is what a graph records ("group_hash") so that a changed file is noticed.
  std::shared_ptr<const Group> group{};
  std::string group_hash{};

  const PortDef* find_input(std::string_view port) const;
  const ParamDef* find_param(std::string_view param) const;
};

// Parses one node file. Throws InputError naming the path and line on malformed metadata.
NodeDef parse_node_file(std::string_view text, const std::string& path);
// Whether a file is a node definition (starts with an fxnode block) or a prelude fragment.
bool is_node_file(std::string_view text);

class NodeLibrary {
 public:
  // The library compiled into the binary (nodes/ at build time).
  static NodeLibrary builtin();

  // Adds or overrides nodes from every .glsl file under dir, then the group files (.json, after
  // the node files they build on). A malformed file is reported in
  // `problems` and skipped; the rest of the library stays usable.
  void add_directory(const std::filesystem::path& dir, std::vector<Diagnostic>& problems);
  void add(NodeDef def);

  const NodeDef* find(std::string_view name) const;
  std::vector<const NodeDef*> all() const;  // sorted by category, then name
  const std::string& prelude() const { return prelude_; }
  // The prelude fragments (files without an fxnode block), prelude.glsl first: the emitter cuts
  // each into declarations and writes the ones a shader uses.
  struct PreludeFragment {
    std::string path;  // "nodes/core/folds.glsl"
    std::string text;
  };
  const std::vector<PreludeFragment>& prelude_fragments() const { return prelude_fragments_; }
  // Problems met while loading the built-in library (malformed files are skipped).
  const std::vector<Diagnostic>& problems() const { return problems_; }

  // The known node name closest to `name` (edit distance), for "did you mean" hints.
  std::string nearest(std::string_view name) const;

  // Group files (path, text): each becomes a node; one that uses another group is added after it
  // (group.cpp). A malformed file, one that would contain itself (named like a type its graph
  // uses) and files that use each other in a circle are reported in `problems` and skipped.
  // add_directory reads its .json files into this; the group fuzz harness calls it directly.
  void add_group_files(const std::vector<std::pair<std::string, std::string>>& files,
                       std::vector<Diagnostic>& problems);

 private:
  std::map<std::string, NodeDef, std::less<>> defs_;
  std::string prelude_;
  std::vector<PreludeFragment> prelude_fragments_;
  std::vector<Diagnostic> problems_;

  void add_file(std::string_view text, const std::string& path, bool is_prelude_fragment,
                std::vector<Diagnostic>& problems);
};

}  // namespace fx
