// SPDX-License-Identifier: MIT
// Sphere tracing on the CPU side through batched distance queries, and the pinhole camera of the
// render node (nodes/output/render.glsl: uv = (2 fragCoord - resolution) / resolution.y, y up).
#include "model/framing.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "model/vec3_math.h"

namespace fx::editor {

namespace {

constexpr double kPi = 3.14159265358979323846;

// Evenly spread unit vectors (a Fibonacci sphere).
std::vector<Vec3> sphere_directions(int n) {
  std::vector<Vec3> out;
  const double golden = kPi * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < n; ++i) {
    double y = 1.0 - 2.0 * (i + 0.5) / n;
    double r = std::sqrt(std::max(0.0, 1.0 - y * y));
    out.push_back({r * std::cos(golden * i), y, r * std::sin(golden * i)});
  }
  return out;
}

struct Basis {
  Vec3 right, up, forward;
};

// The same basis as fx_camera_basis() in render.glsl.
Basis camera_basis(const Vec3& forward, const Vec3& camera_up) {
  Vec3 f = norm(forward);
  Vec3 up = len(camera_up) > 0.0 ? norm(camera_up) : Vec3{0, 1, 0};
  if (std::abs(dot(f, up)) > 0.999) up = std::abs(f[1]) > 0.999 ? Vec3{0, 0, 1} : Vec3{0, 1, 0};
  Vec3 r = norm(cross(up, f));
  return {r, cross(f, r), f};
}

double focal_length(double fov_degrees) { return 1.0 / std::tan(std::clamp(fov_degrees, 1.0, 179.0) * kPi / 360.0); }

// Window pixel to the render node's uv over the frame (y up, one unit = half the frame's height).
std::array<double, 2> pixel_uv(const Viewport& view, double px, double py) {
  const double h = std::max(1e-9, view.y1 - view.y0);
  return {(2.0 * px - (view.x0 + view.x1)) / h, ((view.y0 + view.y1) - 2.0 * py) / h};
}

}  // namespace

namespace {
std::optional<SurfaceExtent> measure_once(const DistanceBatch& distances, const ExtentOptions& options) {
  struct Ray {
    Vec3 dir;
    double travelled = 0;
    bool active = true;
  };
  std::vector<Ray> rays;
  for (const Vec3& d : sphere_directions(options.directions)) rays.push_back({d});
  const double start = options.start_radius;
  std::vector<Vec3> hits;
  for (int iteration = 0; iteration < options.max_iterations; ++iteration) {
    std::vector<size_t> active;
    std::vector<Vec3> points;
    for (size_t i = 0; i < rays.size(); ++i)
      if (rays[i].active) {
        active.push_back(i);
        points.push_back(add(options.around, mul(rays[i].dir, start - rays[i].travelled)));
      }
    if (active.empty()) break;
    std::vector<double> d = distances(points);
    if (d.size() != points.size()) return std::nullopt;  // the probe is unusable
    for (size_t k = 0; k < active.size(); ++k) {
      Ray& ray = rays[active[k]];
      const double remaining = start - ray.travelled;
      if (!std::isfinite(d[k])) {
        ray.active = false;
        continue;
      }
      if (d[k] < 1e-3 * remaining + 1e-6) {  // on (or, at the start, inside) the surface
        hits.push_back(points[k]);
        ray.active = false;
        continue;
      }
      ray.travelled += std::min(d[k], 0.25 * remaining);
      if (start - ray.travelled < 1e-6 * start) ray.active = false;  // reached the aim point: a miss
    }
  }
  if (hits.empty()) return std::nullopt;
  Vec3 lo{std::numeric_limits<double>::max(), std::numeric_limits<double>::max(), std::numeric_limits<double>::max()};
  Vec3 hi = mul(lo, -1.0);
  for (const Vec3& h : hits)
    for (int c = 0; c < 3; ++c) lo[c] = std::min(lo[c], h[c]), hi[c] = std::max(hi[c], h[c]);
  SurfaceExtent extent;
  extent.centre = mul(add(lo, hi), 0.5);
  for (const Vec3& h : hits) extent.radius = std::max(extent.radius, len(sub(h, extent.centre)));
  extent.hits = static_cast<int>(hits.size());
  extent.rays = static_cast<int>(rays.size());
  return extent;
}
}  // namespace

std::optional<SurfaceExtent> measure_surface(const DistanceBatch& distances, const ExtentOptions& options) {
  // Rays aimed at a point off the surface's middle only see the side facing it: aim again at the
  // middle found, until it stays put.
  std::optional<SurfaceExtent> extent = measure_once(distances, options);
  ExtentOptions aim = options;
  for (int pass = 0; pass < 3 && extent; ++pass) {
    if (len(sub(extent->centre, aim.around)) < 0.05 * extent->radius) break;
    aim.around = extent->centre;
    auto next = measure_once(distances, aim);
    if (!next) break;
    extent = next;
  }
  return extent;
}

Viewport uncovered_part(double width, double height, double top, const std::vector<std::array<double, 4>>& panels) {
  Viewport view;
  view.width = std::max(1.0, width);
  view.height = std::max(1.0, height);
  view.x0 = 0, view.y0 = top, view.x1 = view.width, view.y1 = view.height;
  for (const auto& r : panels) {
    if (r[2] <= view.x0 || r[0] >= view.x1 || r[3] <= view.y0 || r[1] >= view.y1) continue;
    const double w = view.x1 - view.x0, h = view.y1 - view.y0;
    const double left = (r[0] - view.x0) * h, right = (view.x1 - r[2]) * h, above = (r[1] - view.y0) * w,
                 below = (view.y1 - r[3]) * w;
    const double best = std::max({left, right, above, below});
    if (best == left) view.x1 = r[0];
    else if (best == right) view.x0 = r[2];
    else if (best == above) view.y1 = r[1];
    else view.y0 = r[3];
  }
  if (view.x1 - view.x0 < 64 || view.y1 - view.y0 < 64)
    view.x0 = 0, view.y0 = 0, view.x1 = view.width, view.y1 = view.height;
  return view;
}

std::array<double, 4> frame_fractions(const Viewport& view) {
  const double w = std::max(1.0, view.width), h = std::max(1.0, view.height);
  return {view.x0 / w, (h - view.y1) / h, (view.x1 - view.x0) / w, (view.y1 - view.y0) / h};
}

Vec3 pixel_ray(const CameraPose& pose, const Viewport& view, double px, double py) {
  const Basis b = camera_basis(sub(pose.target, pose.position), pose.up);
  const auto uv = pixel_uv(view, px, py);
  return norm(add(add(mul(b.right, uv[0]), mul(b.up, uv[1])), mul(b.forward, focal_length(view.fov_degrees))));
}

CameraPose frame_sphere(const Vec3& centre, double radius, const Vec3& forward, const Viewport& view) {
  const double focal = focal_length(view.fov_degrees);
  // The frame's half size across its shorter side in uv units (1 is half its height), less a 10% margin.
  const double w = view.x1 - view.x0, h = std::max(1e-9, view.y1 - view.y0);
  const double half = std::max(1e-3, std::min(w, h) / h / 1.1);
  // The sphere's tangent cone from the camera fits that half angle: sin = r / distance.
  const double distance = std::max(radius, 1e-6) * std::sqrt(1.0 + (focal / half) * (focal / half));
  CameraPose pose;
  pose.target = centre;
  pose.position = sub(centre, mul(norm(forward), distance));
  return pose;
}

}  // namespace fx::editor
