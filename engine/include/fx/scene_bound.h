// SPDX-License-Identifier: MIT
#pragma once
// Where a graph's scene bound comes from, and the host side of the probed bound (issue 12): no
// GL here, so the light fxplorer can tell whether a graph needs a GL context for its bound, and
// the shell arithmetic is tested without one. The probe itself (the field's distances on the
// GPU) is fx/bound_probe.h.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "fx/graph.h"
#include "fx/node_library.h"

namespace fx {

// The render node's bound_radius and what the scene's nodes declare (codegen/bounds.cpp).
enum class SceneBoundSource {
  Explicit,   // bound_radius > 0 (or animated, or linked): the graph's own sphere
  Off,        // bound_radius < 0, or an output node without a bound_radius param
  Automatic,  // 0, and the scene's nodes declare a bound ("bound" metadata)
  Unbounded,  // 0, and some node's missing "bound" leaves the scene unbounded: a probe may help
};

// Read from the graph's structure: a node without "bound" metadata is unbounded; a node with
// one is unbounded when the inputs its expression reads are (an intersection needs only one
// bounded side). A bound that only a param makes unbounded (a Mandelbox of |scale| <= 1) counts
// as declared. Throws InputError for a graph validate_graph refuses.
SceneBoundSource scene_bound_source(const Graph& graph, const NodeLibrary& library);

// The radius every ray of a baked render stays inside: the camera's farthest position from the
// origin (over the keys of an animated camera: each interpolation stays between its keys, per
// component) plus max_distance (its largest key). nullopt, and `why_not` set, when the scene
// can change while the picture is drawn (an animated or linked param of a scene node, a node
// reading the time) or the camera or max_distance is driven by a link.
std::optional<double> probe_reach(const Graph& graph, const NodeLibrary& library, std::string* why_not = nullptr);

// Sample points on the sphere of `radius` about the origin: the centres of a cube's faces cut
// into cells x cells squares, projected onto the sphere (6 cells^2 points). `covering_angle` is
// the largest angle from any direction to the sample of the cell it falls in: a cell projects
// to a convex spherical quadrilateral, so that angle is greatest at one of its corners, and it
// is computed exactly here rather than estimated.
struct ProbeShell {
  std::vector<std::array<double, 3>> points;
  double covering_angle = 0.0;
};
ProbeShell probe_shell(double radius, int cells = 26);

// The radius R < `radius` such that no surface lies between R and `radius`, from the field's
// distances at the shell's points (a lower bound of the distance to the surface, as the sphere
// tracer assumes); nullopt when a distance is not finite or not positive, or the balls leave a
// gap in the shell (see the derivation in scene_bound.cpp).
std::optional<double> shell_inner_radius(double radius, double covering_angle, const std::vector<float>& distances);

// The steepest fall of the field along the shells' radii between two shells of the same
// directions (`outer` > `inner`): max_i (d_outer_i - d_inner_i) / (outer - inner); infinity
// when a value is not finite. A field whose slope exceeds 1 is not a lower bound of the distance
// there (a fractal's log estimate far from it): the probe divides its distances by the slope.
double radial_slope(double outer, const std::vector<float>& at_outer, double inner, const std::vector<float>& at_inner);

// Sets the render node's bound_radius (and bound_center, the origin) on `graph`: a copy that is
// about to be generated, never the user's file.
void set_scene_bound(Graph& graph, double radius);

}  // namespace fx
