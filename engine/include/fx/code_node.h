// SPDX-License-Identifier: MIT
#pragma once
// The code node (docs/code-node.md): a node whose definition lives in the graph, not in a node
// file: `"type": "code"` with a `"code"` object declaring what a node file's metadata declares
// (output, doc, inputs, params, bound) and its GLSL body, the same placeholders ($param,
// @input(...)) and the same signature per output type (docs/node-format.md). The instance
// carries its definition (Node::code), so the passes use it like a library node's.
#include <cstddef>
#include <memory>
#include <string>

#include "fx/graph.h"
#include "fx/node_library.h"

namespace fx {

inline constexpr const char* kCodeNodeType = "code";
// A shared graph's code stays small: the body's size and the declarations are bounded.
inline constexpr std::size_t kMaxCodeBodyBytes = 64 * 1024;
inline constexpr std::size_t kMaxCodeParams = 64;
inline constexpr std::size_t kMaxCodeInputs = 16;
// What a code node's body may cost the machine that draws it (docs/code-node.md, "What a shared
// graph's code can and cannot do"). The generator guards every loop of a body: one call of the
// node's function runs at most kCodeLoopCap iterations (all its loops together), one pixel sample
// at most kCodePixelLoopCap in all code nodes together; past either, every code-node loop of that
// sample stops at once and the node's flag is raised (GeneratedShader::loop_guards).
// Under llvmpipe's own cap of 65535 iterations a loop, past which it drops the pixel (black).
inline constexpr int kCodeLoopCap = 1 << 15;
inline constexpr int kCodePixelLoopCap = 1 << 22;
// The elements of any one array a body declares (glslang's types: dimensions multiplied, struct
// members counted): a driver given float[100000000] spends minutes and gigabytes compiling it.
inline constexpr long long kMaxCodeArrayElements = 4096;

// The definition a node stands on: a code node's own, else its library type's (null if unknown).
const NodeDef* definition_of(const Node& node, const NodeLibrary& library);

// Whether a graph holds a code node (at its top level or inside an inline group): such a graph is
// written as format version 4.
bool has_code_node(const Graph& graph);

// A code node's definition from its parts (name "code", category "code", no library code).
std::shared_ptr<const NodeDef> make_code_def(PortType output, std::string body, std::vector<ParamDef> params = {},
                                             std::vector<PortDef> inputs = {}, std::string doc = "");
// The same definition with another body (what an edit in the inspector's code editor makes).
std::shared_ptr<const NodeDef> with_code_body(const NodeDef& def, std::string body);
// The small working node the add menu creates for `output` (sdf, fold or color): a sphere, a
// box fold step with a `prev` input, a colour from the normal.
std::shared_ptr<const NodeDef> default_code_def(PortType output);

}  // namespace fx
