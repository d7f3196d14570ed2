// SPDX-License-Identifier: MIT
#pragma once
// A Mandelbulber2 scene's [keyframes] or [frames] table as the graph's tracks (part of
// fx/fract_import.h). The table's first row names the columns (`frame;main_camera_x;...`,
// `fractal0_power` for [fractal_1]'s power: its slots count from 0 there), then one row a keyframe
// (or a frame of a flight), and an `interpolation;morphAkima;...` row gives each parameter's curve.
#include <map>
#include <optional>
#include <string>

#include "fract_reader.h"
#include "fx/animation.h"

namespace fx {

// Where a Mandelbulber2 key goes in the graph, and how its value changes on the way.
struct AnimatedParam {
  enum class Map {
    Same,       // the number itself
    Point,      // a position: (x, y, z) there is (x, z, y) here
    Direction,  // a direction: as a point, normalised
    Fov,        // the field-of-view factor: 2 atan(fov / 2), in degrees
  };
  std::string node, type, param;  // the node's id and type
  Map map = Map::Same;
};
// Keyed "section/key": "main_parameters/camera", "fractal_1/power".
using AnimationTargets = std::map<std::string, AnimatedParam>;

// The tracks, or none when the scene has no table with a keyframe. A column nothing maps goes to
// the report; a row that is not one (wrong cell count, a cell not a number, frames not in order)
// is refused with its line.
std::optional<Animation> import_fract_animation(FractReader& r, const AnimationTargets& targets);

}  // namespace fx
