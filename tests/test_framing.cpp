// SPDX-License-Identifier: MIT
// Framing the fractal (editor/model/framing.h) against CPU ports of the example graphs' distance
// estimates: the measured extent must match the surface found by a brute-force scan.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "model/framing.h"
#include "model/vec3_math.h"

namespace {

using namespace fx::editor;

// nodes/fractal/mandelbulb.glsl with the example's params (power 8, 10 iterations, bailout 2).
double mandelbulb_de(const Vec3& p) {
  const double power = 8.0;
  Vec3 z = p;
  double dr = 1.0, r = len(z);
  for (int i = 0; i < 10; ++i) {
    r = len(z);
    if (r > 2.0) break;
    double theta = std::acos(std::clamp(z[2] / std::max(r, 1e-12), -1.0, 1.0)) * power;
    double phi = std::atan2(z[1], z[0]) * power;
    dr = power * std::pow(r, power - 1.0) * dr + 1.0;
    double rp = std::pow(r, power);
    z = add(mul(Vec3{std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)}, rp), p);
  }
  r = len(z);
  return 0.5 * std::log(std::max(r, 1e-12)) * r / dr;
}

// graphs/composed/mandelbox-from-folds.json: box fold 1, sphere fold 0.25/1, z = 2 z + c, 12 times.
double mandelbox_de(const Vec3& p) {
  Vec3 z = p;
  double dr = 1.0;
  for (int i = 0; i < 12; ++i) {
    for (int c = 0; c < 3; ++c) z[c] = std::clamp(z[c], -1.0, 1.0) * 2.0 - z[c];
    double r2 = dot(z, z);
    double k = r2 < 0.25 ? 4.0 : r2 < 1.0 ? 1.0 / r2 : 1.0;
    z = mul(z, k);
    dr *= k;
    z = add(mul(z, 2.0), p);
    dr = dr * 2.0 + 1.0;
  }
  return len(z) / std::abs(dr);
}

DistanceBatch batch(double (*de)(const Vec3&), int* calls = nullptr) {
  return [de, calls](const std::vector<Vec3>& points) {
    if (calls) ++*calls;
    std::vector<double> out;
    for (const auto& p : points) out.push_back(de(p));
    return out;
  };
}

// The outermost radius at which the estimate reads "surface" (below the hit threshold), found by
// stepping in small fixed steps from outside along a latitude-longitude grid of directions: slow,
// but it trusts nothing about the estimate being a bound.
double scanned_extent(double (*de)(const Vec3&), double from, double step) {
  double extent = 0;
  for (int a = 0; a < 24; ++a)
    for (int b = 1; b < 12; ++b) {
      double yaw = a * 2 * 3.14159265358979 / 24, pitch = -1.5707963 + b * 3.14159265358979 / 12;
      Vec3 dir{std::cos(pitch) * std::sin(yaw), std::sin(pitch), std::cos(pitch) * std::cos(yaw)};
      for (double r = from; r > 0; r -= step)
        if (de(mul(dir, r)) < 1e-3 * r) {
          extent = std::max(extent, r);
          break;
        }
    }
  return extent;
}

TEST(Framing, MandelbulbExtentIsTheBulbNotAPoint) {
  // Why the old F failed: at |p| = 20 the bulb's estimate exceeds 20, so "20 - d" framed 0.05.
  EXPECT_GT(mandelbulb_de({20, 0, 0}), 20.0);
  const double real = scanned_extent(mandelbulb_de, 2.0, 0.002);
  ASSERT_GT(real, 1.0);
  ASSERT_LT(real, 1.4);
  int calls = 0;
  auto extent = measure_surface(batch(mandelbulb_de, &calls));
  ASSERT_TRUE(extent.has_value());
  EXPECT_NEAR(extent->radius, real, 0.2 * real) << "real extent " << real;
  EXPECT_LT(len(extent->centre), 0.2) << "the bulb sits at the origin";
  EXPECT_GT(extent->hits, extent->rays / 2) << "rays from every side reach the bulb";
  EXPECT_LT(calls, 400) << "one batched query per marching step, not one per ray";
}

TEST(Framing, MandelboxExtentIsTight) {
  const double real = scanned_extent(mandelbox_de, 14.0, 0.01);
  ASSERT_GT(real, 5.0);
  auto extent = measure_surface(batch(mandelbox_de));
  ASSERT_TRUE(extent.has_value());
  EXPECT_NEAR(extent->radius, real, 0.1 * real) << "real extent " << real;
  EXPECT_LT(extent->radius, 12.0) << "tighter than the old six-axis probe's 12.5";
}

TEST(Framing, AnEmptySceneHasNoExtent) {
  auto nothing = [](const std::vector<Vec3>& points) { return std::vector<double>(points.size(), 1e9); };
  EXPECT_FALSE(measure_surface(nothing).has_value());
  auto broken = [](const std::vector<Vec3>&) { return std::vector<double>{}; };
  EXPECT_FALSE(measure_surface(broken).has_value());
}

TEST(Framing, AnOffCentreSphereIsFoundWhereItIs) {
  // A unit sphere at (3, 0, 0), seen by rays aimed at the origin: hits only from one side.
  auto sphere = [](const std::vector<Vec3>& points) {
    std::vector<double> out;
    for (const auto& p : points) out.push_back(len(sub(p, {3, 0, 0})) - 1.0);
    return out;
  };
  auto extent = measure_surface(sphere);
  ASSERT_TRUE(extent.has_value());
  EXPECT_NEAR(extent->centre[0], 3.0, 0.15);
  EXPECT_NEAR(extent->radius, 1.0, 0.2);
}

// Distance from point c to the line through o along unit d.
double distance_to_ray(const Vec3& c, const Vec3& o, const Vec3& d) {
  Vec3 v = sub(c, o);
  return len(sub(v, mul(d, dot(v, d))));
}

TEST(Framing, SphereFillsAndIsCentredInTheVisibleRectangle) {
  // 1920x1080 with an inspector on the right (340 px) and the node panel at the bottom (430 px).
  Viewport view{1920, 1080, 0, 20, 1580, 650, 60};
  const Vec3 centre{0.5, -0.2, 0.1};
  const double radius = 1.2;
  CameraPose pose = frame_sphere(centre, radius, {-2, -0.9, 1.1}, view);
  for (int c = 0; c < 3; ++c)
    EXPECT_NEAR(pose.target[c], centre[c], 1e-12) << "the orbit target is the subject's centre, not beside it";
  const double cx = 0.5 * (view.x0 + view.x1), cy = 0.5 * (view.y0 + view.y1);
  EXPECT_LT(distance_to_ray(centre, pose.position, pixel_ray(pose, view, cx, cy)), 1e-6)
      << "centre at the middle of the free part";
  EXPECT_NEAR(dot(norm(sub(pose.target, pose.position)), norm(Vec3{-2, -0.9, 1.1})), 1.0, 1e-9)
      << "the view direction is kept";
  // The rectangle's edges miss the sphere (it fits); most of the way there they still hit it (it fills).
  const std::array<std::array<double, 2>, 4> edges = {{{view.x0, cy}, {view.x1, cy}, {cx, view.y0}, {cx, view.y1}}};
  for (const auto& e : edges) {
    EXPECT_GT(distance_to_ray(centre, pose.position, pixel_ray(pose, view, e[0], e[1])), radius);
    double hx = cx + 0.7 * (e[0] - cx), hy = cy + 0.7 * (e[1] - cy);
    const bool across_short_side = std::abs(e[1] - cy) > std::abs(e[0] - cx);  // the rectangle is wider than tall
    if (across_short_side) {
      EXPECT_LT(distance_to_ray(centre, pose.position, pixel_ray(pose, view, hx, hy)), radius);
    }
  }
}

TEST(Framing, TheFrameIsTheRendersImage) {
  // The frame's fractions (GL's way up) are what the progressive render is given, and a pixel at
  // the frame's corner looks where the render's corner pixel does: uv (+-aspect, +-1).
  Viewport view{1920, 1080, 0, 20, 1580, 750, 60};
  const auto f = frame_fractions(view);
  EXPECT_DOUBLE_EQ(f[0], 0.0);
  EXPECT_DOUBLE_EQ(f[1], (1080.0 - 750.0) / 1080.0);
  EXPECT_DOUBLE_EQ(f[2], 1580.0 / 1920.0);
  EXPECT_DOUBLE_EQ(f[3], 730.0 / 1080.0);
  const CameraPose pose{{0, 0, -5}, {0, 0, 0}};
  const Vec3 corner = pixel_ray(pose, view, view.x1, view.y0);  // top right
  const double focal = 1.0 / std::tan(30.0 * 3.14159265358979323846 / 180.0);
  EXPECT_NEAR(corner[0] / corner[2], (1580.0 / 730.0) / focal, 1e-9);
  EXPECT_NEAR(corner[1] / corner[2], 1.0 / focal, 1e-9);
  // A rolled camera (camera_up) looks where the render's rolled basis does: up along its up.
  const CameraPose rolled{{0, 0, -5}, {0, 0, 0}, {1, 0, 0}};
  const Vec3 top = pixel_ray(rolled, view, 0.5 * (view.x0 + view.x1), view.y0);  // top middle
  EXPECT_NEAR(top[1], 0.0, 1e-9);
  EXPECT_NEAR(top[0] / top[2], 1.0 / focal, 1e-9) << "the top of the picture is +x";
}

}  // namespace

namespace {

TEST(Framing, UncoveredPartIsLeftOfTheInspectorAboveTheCanvas) {
  // The default layout at 1920x1080: menu 20 px, inspector on the right, node canvas at the bottom
  // left of it, status line along the bottom.
  const std::vector<std::array<double, 4>> panels = {
      {1580, 20, 1920, 1050}, {0, 620, 1580, 1050}, {0, 1050, 1920, 1080}};
  Viewport v = uncovered_part(1920, 1080, 20, panels);
  EXPECT_DOUBLE_EQ(v.x0, 0);
  EXPECT_DOUBLE_EQ(v.y0, 20);
  EXPECT_DOUBLE_EQ(v.x1, 1580);
  EXPECT_DOUBLE_EQ(v.y1, 620);
  EXPECT_DOUBLE_EQ(v.width, 1920);
  // A panel covering nearly everything: frame into the whole window instead.
  Viewport whole = uncovered_part(800, 600, 20, {{0, 0, 790, 600}});
  EXPECT_DOUBLE_EQ(whole.x1 - whole.x0, 800);
}

}  // namespace
