// SPDX-License-Identifier: MIT
#pragma once
// A Mandelbulber2 scene (fx/fract_file.h) as an ordinary fxplorer graph: the formula as its node,
// the camera, the main light and the background. Every setting the file gives that the graph
// does not carry is named in the report; a scene it cannot express (a formula with no node here,
// a hybrid, a boolean scene) is refused with the formula's id and name, never approximated by
// another formula.
//
// Conventions (docs/import.md): Mandelbulber2 is z up and right-handed, fxplorer y up and
// left-handed, so a point (x, y, z) there is (x, z, y) here (a swap of two axes is a mirror, which
// turns one handedness into the other); the Mandelbox and the Menger sponge are symmetric under
// that swap, so their nodes take the coordinates as they are. `camera_top` becomes the render
// node's `camera_up` (the roll). The field of view is a factor there: the vertical angle here is
// 2 atan(fov / 2). The Mandelbox's radii are plain there and squared here.
#include <string>
#include <vector>

#include "fx/fract_file.h"
#include "fx/graph.h"
#include "fx/node_library.h"

namespace fx {

struct FractImport {
  Graph graph;
  std::string formula;              // "Mandelbox (8)"
  std::vector<std::string> report;  // "key value: why it is not in the graph", in the file's order
};

struct FractImportOptions {
  // The scene's [keyframes] or [frames] as tracks. Off: the still alone, as Mandelbulber2 renders
  // the file (with tracks, time 0 shows the first keyframe, which need not be the still).
  bool animation = true;
};

// Throws InputError naming the file, the line and the key for a scene it refuses.
FractImport import_fract(const FractFile& file, const NodeLibrary& library, const FractImportOptions& options = {});

// Mandelbulber2's name for a formula id ("" for one this table does not know).
std::string fract_formula_name(int id);

}  // namespace fx
