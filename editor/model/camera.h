// SPDX-License-Identifier: MIT
#pragma once
// The viewer's camera, window-free: the seed's orbit (drag rotates around a target, wheel/keys
// zoom) and a free-flying world camera (WASD/QE + mouse look) whose speed follows the distance to
// the surface, so a user can dive into a Mandelbox hole. Frame-rate independent (seconds in).
#include <array>

namespace fx::editor {

using Vec3 = std::array<double, 3>;

struct FlyKeys {
  bool forward = false, back = false, left = false, right = false, up = false, down = false;
  bool fast = false;  // shift: 4x
  bool any() const { return forward || back || left || right || up || down; }
};

class Camera {
 public:
  enum class Mode { Orbit, Fly };

  // `up`: the render node's camera_up, the axis orbit and mouse look turn about and Q/E move along.
  void set(const Vec3& position, const Vec3& target, const Vec3& up = {0.0, 1.0, 0.0});
  const Vec3& position() const { return position_; }
  const Vec3& up() const { return up_; }
  const Vec3& target() const { return target_; }
  double distance() const;  // position to target
  Mode mode = Mode::Orbit;

  // Orbit: a mouse drag of (dx, dy) pixels turns the camera around the target.
  void orbit(double dx, double dy);
  // Zoom: `steps` wheel notches (positive = closer), distance scaled by 0.85 per notch.
  void zoom(double steps);
  // Fly: turn the view direction around the camera (mouse look), in pixels.
  void look(double dx, double dy);
  // Fly: move for `seconds` at a speed of `surface_distance` per second (x4 with fast), so the
  // approach slows near the surface; the target moves along, keeping the view direction.
  void fly(const FlyKeys& keys, double seconds, double surface_distance);
  // Frame a sphere of `radius` about the origin at the vertical field of view `fov_degrees`,
  // keeping the current viewing direction.
  void frame(double radius, double fov_degrees);

  static constexpr double kRadiansPerPixel = 0.006;

 private:
  Vec3 position_{0.0, 0.0, -3.0};
  Vec3 target_{0.0, 0.0, 0.0};
  Vec3 up_{0.0, 1.0, 0.0};
};

}  // namespace fx::editor
