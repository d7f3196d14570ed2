// SPDX-License-Identifier: MIT
// Camera motion in spherical coordinates around the target (orbit) or the eye (fly), about the
// camera's up (the render node's camera_up: y by default, z for an imported Mandelbulber2 scene).
#include "model/camera.h"

#include <algorithm>
#include <cmath>

#include "model/vec3_math.h"

namespace fx::editor {

namespace {
constexpr double kMaxPitch = 1.55;  // just short of straight up/down, where the basis flips

// Direction (unit) from yaw/pitch and back.
Vec3 direction(double yaw, double pitch) {
  return {std::cos(pitch) * std::sin(yaw), std::sin(pitch), std::cos(pitch) * std::cos(yaw)};
}
void angles(const Vec3& d, double& yaw, double& pitch) {
  Vec3 n = norm(d);
  pitch = std::asin(std::clamp(n[1], -1.0, 1.0));
  yaw = std::atan2(n[0], n[2]);
}

// The rotation that takes y to `up` (the shortest one; the identity for y itself, so a y-up
// camera moves exactly as it did before cameras had an up), applied forwards and backwards.
struct UpFrame {
  Vec3 x, y, z;  // the columns: where x, y and z go
  Vec3 to_world(const Vec3& v) const { return add(add(mul(x, v[0]), mul(y, v[1])), mul(z, v[2])); }
  Vec3 to_local(const Vec3& v) const { return {dot(x, v), dot(y, v), dot(z, v)}; }
};
UpFrame up_frame(const Vec3& up) {
  const Vec3 u = norm(up);
  const double c = u[1];  // cos of the angle from y
  if (c > 1.0 - 1e-12) return {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  if (c < -1.0 + 1e-12) return {{1, 0, 0}, {0, -1, 0}, {0, 0, -1}};  // half a turn about x
  // Rodrigues about k = y x u / |y x u|, by the angle whose cosine is c.
  const Vec3 k = norm(cross({0, 1, 0}, u));
  const double sn = std::sqrt(1.0 - c * c);
  const auto rotate = [&](const Vec3& v) {
    return add(add(mul(v, c), mul(cross(k, v), sn)), mul(k, dot(k, v) * (1.0 - c)));
  };
  return {rotate({1, 0, 0}), u, rotate({0, 0, 1})};
}
}  // namespace

void Camera::set(const Vec3& position, const Vec3& target, const Vec3& up) {
  position_ = position;
  target_ = target;
  up_ = len(up) > 1e-9 ? norm(up) : Vec3{0, 1, 0};
  if (len(sub(position_, target_)) < 1e-9) position_ = add(target_, up_frame(up_).to_world({0, 0, -1}));
}

double Camera::distance() const { return len(sub(position_, target_)); }

void Camera::orbit(double dx, double dy) {
  const UpFrame frame = up_frame(up_);
  double yaw, pitch;
  angles(frame.to_local(sub(position_, target_)), yaw, pitch);  // from the target out to the eye
  yaw -= dx * kRadiansPerPixel;
  pitch = std::clamp(pitch + dy * kRadiansPerPixel, -kMaxPitch, kMaxPitch);
  position_ = add(target_, mul(frame.to_world(direction(yaw, pitch)), distance()));
}

void Camera::zoom(double steps) {
  double d = std::clamp(distance() * std::pow(0.85, steps), 1e-5, 1e4);
  position_ = add(target_, mul(norm(sub(position_, target_)), d));
}

void Camera::look(double dx, double dy) {
  const UpFrame frame = up_frame(up_);
  double yaw, pitch;
  angles(frame.to_local(sub(target_, position_)), yaw, pitch);  // from the eye to the target
  yaw += dx * kRadiansPerPixel;
  pitch = std::clamp(pitch - dy * kRadiansPerPixel, -kMaxPitch, kMaxPitch);
  target_ = add(position_, mul(frame.to_world(direction(yaw, pitch)), distance()));
}

void Camera::fly(const FlyKeys& keys, double seconds, double surface_distance) {
  Vec3 forward = norm(sub(target_, position_));
  Vec3 right = norm(cross(up_, forward));
  Vec3 up = up_;
  Vec3 move{0, 0, 0};
  if (keys.forward) move = add(move, forward);
  if (keys.back) move = sub(move, forward);
  if (keys.right) move = add(move, right);
  if (keys.left) move = sub(move, right);
  if (keys.up) move = add(move, up);
  if (keys.down) move = sub(move, up);
  if (len(move) == 0) return;
  double speed = std::clamp(surface_distance, 1e-5, 100.0) * (keys.fast ? 4.0 : 1.0);
  Vec3 step = mul(norm(move), speed * seconds);
  position_ = add(position_, step);
  target_ = add(target_, step);
}

void Camera::frame(double radius, double fov_degrees) {
  double half = std::max(0.05, fov_degrees * 3.14159265358979 / 360.0);
  double d = std::max(1e-3, radius) / std::sin(half) * 1.1;
  Vec3 out = norm(sub(position_, target_));
  target_ = {0, 0, 0};
  position_ = mul(out, d);
}

}  // namespace fx::editor
