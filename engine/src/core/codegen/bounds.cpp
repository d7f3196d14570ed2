// SPDX-License-Identifier: MIT
// Automatic scene bounds (issue 12). Each sdf node declares in its metadata ("bound") a GLSL
// expression for a sphere holding its surface, as a function of its params and of its inputs'
// bounds (@in.bound): fractals from their escape radius, primitives exactly, space nodes and
// combinators by transforming or combining their inputs' spheres with the helpers of
// nodes/core/bounds.glsl. A node without one is unbounded, and so is everything built on it
// (union with unbounded is unbounded): no probe of the field, the march just runs unclipped.
//
// The bound is GLSL rather than a number computed here so that it follows the params as they
// change: in the viewer they are uniforms (no recompile for a slider), and when baked the
// driver folds the whole chain of nb_ calls into one constant. The render node's march and
// shadow rays clip to the scene's bound (nodes/output/render.glsl, fx_scene_bounds).
#include "fx/codegen_passes.h"

namespace fx::passes {

std::string bound_function(const std::string& name, const std::string& substituted_bound) {
  const bool declared = substituted_bound.find_first_not_of(" \t\r\n") != std::string::npos;
  return "vec4 nb_" + name + "() { return " + (declared ? substituted_bound : std::string("FX_BOUND_ALL")) + "; }";
}

std::string input_bound_glsl(const PortDef& port, const std::string* fed_name) {
  if (fed_name) return "nb_" + *fed_name + "()";
  return port.default_function.empty() ? "FX_BOUND_NONE" : "FX_BOUND_ALL";
}

}  // namespace fx::passes
