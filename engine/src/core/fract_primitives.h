// SPDX-License-Identifier: MIT
#pragma once
// A Mandelbulber2 scene's primitives (primitive_<kind>_<n>_<field> keys: sphere, box, plane,
// water, cylinder, torus) as fxplorer's sdf nodes in Mandelbulber2's own z-up axes, for the
// importer to join to the fractal under its z_up node (docs/import.md).
#include <string>

#include "fract_graph_builder.h"
#include "fract_reader.h"

namespace fx {

// `sdf` where Mandelbulber2 puts an object (a primitive, a boolean scene's formula), its frame's
// nodes added outermost last: repeated every `repeat` in its own frame (0: once on that axis),
// turned so that its point is Rz Ry Rx (p - position) (angles in degrees: the undoing of x
// outermost), moved to `position`. Returns the outermost node.
std::string place_in_scene(GraphBuilder& b, const std::string& tag, std::string sdf,
                           const std::array<double, 3>& position, const std::array<double, 3>& rotation,
                           const std::array<double, 3>& repeat, double y);

// The union of the scene's enabled primitives, or "" when it has none. A kind fxplorer has no
// node for (cone, circle, rectangle) is reported.
std::string add_fract_primitives(GraphBuilder& b, FractReader& r);

}  // namespace fx
