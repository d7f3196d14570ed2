// SPDX-License-Identifier: MIT
// Analytic checks of the whole render path (graph -> generated camera and march -> renderer ->
// read-back orientation) against geometry that cannot be tuned: a pinhole camera's image of a
// sphere and of a ground plane's horizon.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "render_test_support.h"

namespace {

using fx::test::red_sum;

constexpr double kPi = 3.14159265358979323846;

double radians(double degrees) { return degrees * kPi / 180.0; }

// White surface, black background, no light, gamma 1: a pixel's red is its covered fraction.
std::string coverage_graph(const std::string& scene_node, const std::string& render_params) {
  return R"({"format": "fxplorer-graph", "version": 1, "title": "coverage", "output": "render",
    "nodes": [)" +
         scene_node + R"(,
      {"id": "white", "type": "solid_color", "params": {"color": [1.0, 1.0, 1.0]}},
      {"id": "render", "type": "render", "params": {"gamma": 1.0, "tonemap": "none", "exposure": 1.0, )" +
         render_params + R"(}}],
    "links": [{"from": "scene.out", "to": "render.scene"}, {"from": "white.out", "to": "render.color"}]})";
}

TEST(RenderAnalytic, SphereCoversThePinholeDisc) {
  constexpr double kRadius = 1.0, kDistance = 4.0, kFovDegrees = 50.0;
  constexpr int kWidth = 192, kHeight = 108;
  const std::string json =
      coverage_graph(R"({"id": "scene", "type": "sphere", "params": {"radius": 1.0}})",
                     R"("camera_position": [0.0, 0.0, -4.0], "camera_target": [0.0, 0.0, 0.0], "fov": 50.0,
         "threshold": "absolute", "epsilon": 0.00001, "max_steps": 512)");
  const fx::Image image = fx::test::render_shader(fx::test::shader_for_graph(json), kWidth, kHeight, 16);

  // The silhouette is the cone of half-angle asin(r/d); on the image plane (focal length
  // 1/tan(fov/2) in units of half the image height) that is a disc of radius focal*tan(angle).
  const double focal = 1.0 / std::tan(radians(kFovDegrees) / 2.0);
  const double predicted_px = focal * std::tan(std::asin(kRadius / kDistance)) * kHeight / 2.0;
  const double covered = red_sum(image, 0, 0, kWidth, kHeight);
  const double measured_px = std::sqrt(covered / kPi);
  EXPECT_NEAR(measured_px, predicted_px, 1.0) << "covered " << covered << " px^2";

  // Centred: the covered area splits evenly between the halves.
  const double left = red_sum(image, 0, 0, kWidth / 2, kHeight), top = red_sum(image, 0, 0, kWidth, kHeight / 2);
  EXPECT_NEAR(left, covered / 2.0, covered * 0.01);
  EXPECT_NEAR(top, covered / 2.0, covered * 0.01);
  // Nothing outside the predicted disc (plus a pixel).
  EXPECT_LT(image.pixel(0, 0)[0], 0.01f);
  EXPECT_LT(image.pixel(kWidth / 2, static_cast<int>(kHeight / 2 - predicted_px - 2))[0], 0.01f);
  EXPECT_GT(image.pixel(kWidth / 2, kHeight / 2)[0], 0.99f);
}

TEST(RenderAnalytic, GroundPlaneHorizonIsWhereThePitchPutsIt) {
  constexpr double kPitchDegrees = 15.0, kFovDegrees = 60.0, kEyeHeight = 1.0;
  constexpr int kWidth = 160, kHeight = 90;
  // Looking down by the pitch: the horizon (the direction of horizontal rays) rises above the
  // image centre by focal*tan(pitch) half-heights.
  const double drop = std::tan(radians(kPitchDegrees));
  // An absolute hit threshold: the footprint threshold is a cone test that (rightly) lets rays
  // within a pixel above the horizon touch the plane, which would raise it by about a pixel.
  const std::string json = coverage_graph(
      R"({"id": "scene", "type": "plane", "params": {"normal": [0.0, 1.0, 0.0], "height": 0.0}})",
      R"("camera_position": [0.0, 1.0, 0.0], "camera_target": [0.0, )" + std::to_string(kEyeHeight - drop) +
          R"(, 1.0], "fov": 60.0, "threshold": "absolute", "epsilon": 0.001, "max_steps": 4096,
             "max_distance": 10000.0)");
  const fx::Image image = fx::test::render_shader(fx::test::shader_for_graph(json), kWidth, kHeight, 16);

  const double focal = 1.0 / std::tan(radians(kFovDegrees) / 2.0);
  const double horizon_from_top = kHeight / 2.0 - focal * drop * kHeight / 2.0;
  // Ground pixels per column = rows below the horizon; average the middle columns.
  const int x0 = kWidth / 4, x1 = 3 * kWidth / 4;
  const double ground_rows = red_sum(image, x0, 0, x1, kHeight) / (x1 - x0);
  EXPECT_NEAR(kHeight - ground_rows, horizon_from_top, 1.0);
  // Sky on top, ground below: the read-back is not upside down.
  EXPECT_LT(image.pixel(kWidth / 2, 0)[0], 0.01f);
  EXPECT_GT(image.pixel(kWidth / 2, kHeight - 1)[0], 0.99f);
}

}  // namespace
