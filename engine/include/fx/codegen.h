// SPDX-License-Identifier: MIT
#pragma once
// The code generator: graph -> one GLSL fragment shader plus its parameter table.
#include <cstdint>
#include <set>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "fx/codegen_targets.h"
#include "fx/graph.h"
#include "fx/node_library.h"

namespace fx {

inline constexpr const char* kGeneratorVersion = "fxplorer-codegen 1";

struct CodegenOptions {
  Target target = Target::Glsl;
  bool bake = false;  // params become constants (always for targets that bake, see TargetInfo)
  // When baking: these (node id, param) stay uniforms, everything else as the target bakes it.
  // The viewer's drag program (glsl-baked but what is being dragged, editor/model/bake_schedule.h).
  // Named as the graph names them: a group's exposed param by the group node ("box", "scale").
  // An enum param stays a constant all the same: it picks code, and a choice is never dragged
  // (the viewer regenerates its programs on one).
  std::set<std::pair<std::string, std::string>> live_params;
  // When baking: a param its node file marks "loop" (a loop count) is emitted as the constant
  // plus a zero the driver cannot see (fx_loop_count), so it does not unroll the loop. Off:
  // the plain constant, the program as before (bench_scenes --compare-unroll times both).
  bool opaque_loops = true;
  // Target glsl-live: a param at one of its node file's "fast_values" (and not in live_params)
  // is a constant, listed in GeneratedShader::fast_constants. Off: every param but enums a
  // uniform, whatever its value (the viewer's general uniform program, once a drag has moved
  // such a param off its fast value).
  bool fast_values = true;
  // A graph of more nodes than this writes each sdf node that one other sdf node calls once
  // inside its consumer's function, and its bound inside its consumer's bound: glslang's link
  // checks are quadratic in the number of functions (codegen/inline_nodes.h). Smaller graphs
  // keep one function per node, the shader as readable as the graph. Tests set 0 to inline all.
  long long inline_above_nodes = 256;

  // Not an aggregate, so that `{target, bake}` leaves live_params empty without a
  // missing-initializer warning at every call.
  CodegenOptions() = default;
  CodegenOptions(Target target_, bool bake_ = false) : target(target_), bake(bake_) {}
};

// One uniform the renderer or editor sets without recompiling.
struct ParamSlot {
  std::string uniform;  // u_<node>_<param>
  std::string node_id;
  std::string param;
  ParamType type = ParamType::Float;
  std::vector<double> value;  // the graph's value (or the default), as components
  double min = 0.0, max = 0.0;
  bool has_range = false;
};

struct GeneratedShader {
  std::string source;
  std::vector<ParamSlot> params;
  // Target glsl-live: the params made constants because they were at a fast value (their slot's
  // value is the constant's). The program is the graph's while each still has that value.
  std::vector<ParamSlot> fast_constants;
  // Where each line of source came from: line_origins[i] describes line i+1.
  struct LineOrigin {
    std::string node_id;  // the node instance ("" for generator-written lines)
    std::string file;     // the node file ("" for generator-written lines)
    int line = 0;         // 1-based line in that file
    // A code node's body (fx/code_node.h): `line` is the line inside the body (0: the
    // function's signature or closing brace, which the generator wrote).
    bool code_body = false;
  };
  std::vector<LineOrigin> line_origins;
  std::uint64_t hash = 0;        // of the source less uniform defaults: keys the program cache
  int node_count = 0;            // nodes reachable from the output
  Target target = Target::Glsl;  // what it was generated for (target_info(target): its dialect)
  // The code nodes whose loops the generator guarded (fx/code_node.h, kCodeLoopCap), by guard
  // slot. On the glsl, glsl-baked and glsl-live targets a fired guard sets its slot's word in
  // the buffer at kLoopGuardBinding (1: the per-call cap, 2: the per-pixel one), which the
  // renderer reads back (Renderer::loop_guard_hits); the other targets only break out.
  std::vector<std::string> loop_guards;

  const ParamSlot* find_param(std::string_view node_id, std::string_view param) const;
  // The node that produced a 1-based line, "" if none.
  const std::string& node_at_line(int line) const;
  const LineOrigin* origin_of_line(int line) const;
};

// The shader storage binding of the loop guards' flags (GeneratedShader::loop_guards).
inline constexpr int kLoopGuardBinding = 0;

// A code node whose loop guard fired while drawing: the node and which cap stopped it.
struct LoopGuardHit {
  std::string node_id;
  bool pixel_cap = false;  // kCodePixelLoopCap (all code nodes in one pixel), else kCodeLoopCap
  bool operator==(const LoopGuardHit&) const = default;
};
// What happened, for a diagnostic naming the node: "a loop ran past 65536 iterations; the picture
// is cut short".
std::string loop_guard_message(const LoopGuardHit& hit);

// The same program: equal sources but for uniforms' default values (what GeneratedShader::hash
// leaves out; the renderer sets every uniform from the param table at set_shader). The program
// cache's guard against a hash collision, so a drag program made at other dragged values is reused.
bool same_program(std::string_view a, std::string_view b);

// Runs every pass. Throws InputError (with node ids and JSON pointers) on a bad graph.
GeneratedShader generate_shader(const Graph& graph, const NodeLibrary& library, const CodegenOptions& options = {});

}  // namespace fx
