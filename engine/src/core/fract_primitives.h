// SPDX-License-Identifier: MIT
#pragma once
// A Mandelbulber2 scene's primitives (primitive_<kind>_<n>_<field> keys: sphere, box, plane,
// water, cylinder, torus) as fxplorer's sdf nodes in Mandelbulber2's own z-up axes, for the
// importer to join to the fractal under its z_up node (docs/import.md).
#include <string>

#include "fract_graph_builder.h"
#include "fract_reader.h"

namespace fx {

// The union of the scene's enabled primitives, or "" when it has none. A kind fxplorer has no
// node for (cone, circle, rectangle) is reported.
std::string add_fract_primitives(GraphBuilder& b, FractReader& r);

}  // namespace fx
