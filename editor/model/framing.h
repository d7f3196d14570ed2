// SPDX-License-Identifier: MIT
#pragma once
// Framing the fractal without a window: find the surface's extent by sphere tracing rays through a
// distance field given as a batched callback (the viewer's GPU distance probe; a CPU estimate in
// tests), then place the camera so that extent fills the render's frame, which the viewer lays on
// the part of the window its panels leave.
#include <array>
#include <functional>
#include <optional>
#include <vector>

namespace fx::editor {

using Vec3 = std::array<double, 3>;

// Distances of the scene at many points in one call (one GPU round trip in the viewer).
using DistanceBatch = std::function<std::vector<double>(const std::vector<Vec3>& points)>;

struct SurfaceExtent {
  Vec3 centre{0, 0, 0};  // middle of the box holding every surface hit
  double radius = 0;     // of the sphere about `centre` holding every hit
  int hits = 0, rays = 0;
};

struct ExtentOptions {
  Vec3 around{0, 0, 0};         // rays aim at this point (the camera target)
  double start_radius = 100.0;  // from a sphere this far out
  int directions = 192;
  int max_iterations = 400;
};

// Rays from a sphere of directions about `around`, each marched inwards towards it. A distance
// estimate far from a fractal is not a bound (a Mandelbulb's reads ~30 at |p| = 20), so a step never
// exceeds a quarter of the remaining way to `around`; near the surface it is the estimate itself.
// A ray that reaches `around` without a hit counts as a miss. Empty when nothing is hit.
std::optional<SurfaceExtent> measure_surface(const DistanceBatch& distances, const ExtentOptions& options = {});

// Where the render's frame lies in the window, in window pixels (y down). The viewer draws the
// camera's image into the part of the window its panels leave (the frame), so that part shows what
// F12 and `fxplorer render` give; under the panels is the view beyond the frame's edges.
struct Viewport {
  double width = 1, height = 1;           // the whole window
  double x0 = 0, y0 = 0, x1 = 1, y1 = 1;  // the frame
  double fov_degrees = 60;                // vertical, across the frame (the render node's camera)
};

// The part of a width x height window below `top` (the menu bar) that the panels (x0, y0, x1, y1)
// leave uncovered: for each panel, the larger of the parts left, right, above and below it. The
// whole window when what is left is too small to frame into.
Viewport uncovered_part(double width, double height, double top, const std::vector<std::array<double, 4>>& panels);

// The frame as fractions of the window, GL's way up (y = 0 at the bottom): x, y, width, height
// (fx::ImageFrame, for the progressive render).
std::array<double, 4> frame_fractions(const Viewport& view);

struct CameraPose {
  Vec3 position, target;
  Vec3 up{0.0, 1.0, 0.0};  // the render node's camera_up
};

// A camera looking along `forward` (the current view direction) at the sphere (centre, radius):
// the target is the centre (orbiting pivots about the subject), and the distance shows the
// sphere whole in the frame, with a small margin.
CameraPose frame_sphere(const Vec3& centre, double radius, const Vec3& forward, const Viewport& view);

// Where a window pixel looks for a camera at `pose` (the render node's pinhole model over the
// frame; pixels outside the frame look past its edges).
Vec3 pixel_ray(const CameraPose& pose, const Viewport& view, double px, double py);

}  // namespace fx::editor
