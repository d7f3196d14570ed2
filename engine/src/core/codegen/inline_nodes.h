// SPDX-License-Identifier: MIT
#pragma once
// Large graphs: single-use sdf nodes written inside their consumer's function (issue 25).
//
// glslang's link checks (TIntermediate::checkCallGraphCycles / checkCallGraphBodies) are
// quadratic in the number of functions and calls, and a graph's shader had two functions per
// sdf node (n_<name> and its bound nb_<name>): an 8 000-node chain took minutes to check. A
// graph of more than CodegenOptions::inline_above_nodes nodes therefore has each sdf node that
// one other sdf node calls once (a chain of space transforms, a tree of unions) written as a
// block in its consumer's body, and its bound as a local of its consumer's bound function:
//
//   vec3 np_moved = p * nh_spin_rotation;   (was the call `return n_moved(p * nh_spin_rotation);`)
//   // [moved] translate
//   Sdf nr_moved;
//   {
//     vec3 p = np_moved;
//     nr_moved = n_ball(p - u_moved_offset);
//   }
//   return nr_moved;
//
// Blocks nest at most kMaxInlineDepth deep (then a node keeps its function), so a chain of N
// nodes is about N / kMaxInlineDepth functions. Only shapes that keep the meaning are inlined:
// the callee's one `return` is its last statement, the call is the whole initialiser of a
// declaration or the whole value of a `return` at the top level of the consumer's body, and
// neither is a code node (whose body lines map to glslang's errors by their own rules).
// Every line keeps the origin of the node that wrote it, so glslang's errors still name it.
#include <string>
#include <string_view>
#include <vector>

#include "fx/codegen_passes.h"

namespace fx::passes {

struct OriginLine {
  std::string text;
  GeneratedShader::LineOrigin origin;
  int indent = 0;  // spaces written before the text (an inlined block's depth)
};
using OriginLines = std::vector<OriginLine>;

// The lines of a node body, trailing blank lines dropped, each with its origin: `origin`'s line
// advancing with them (left 0 when it is 0).
OriginLines origin_lines(std::string_view body, GeneratedShader::LineOrigin origin);

// Nesting of inlined blocks in one function: a bound for glslang's and the drivers' recursive
// passes over deep statements.
constexpr int kMaxInlineDepth = 32;

// What emit has of each scheduled sdf (or other) node before writing it.
struct NodeCode {
  OriginLines body;                   // the substituted instance body
  std::string bound;                  // sdf nodes: the substituted "bound" expression ("" unbounded)
  GeneratedShader::LineOrigin frame;  // of the lines the generator writes for the node
  std::string heading;                // "// [<id>] <type>"
};

struct InlinePlan {
  std::vector<char> inlined;                  // per node: written inside its consumer, no n_<name>
  std::vector<char> bound_inlined;            // per node: its bound a local of its consumer's, no nb_<name>
  std::vector<OriginLines> body;              // per node: the body with the blocks of the nodes inlined into it
  std::vector<OriginLines> bound_statements;  // per node: the locals its bound reads (nbr_<name>)
  std::vector<std::string> bound;             // per node: its bound expression
};

// The plan for the scheduled nodes (`code` indexed like graph.nodes). Disabled: every node its
// own function, the bodies and bounds as given.
InlinePlan plan_inlining(const GraphIndex& index, const std::vector<int>& order, const std::vector<std::string>& names,
                         std::vector<NodeCode> code, bool enabled);

// `vec4 nb_<name>()` over several lines: the locals, then the bound.
OriginLines bound_function_lines(const std::string& name, const OriginLines& statements, const std::string& bound,
                                 const GeneratedShader::LineOrigin& frame);

}  // namespace fx::passes
