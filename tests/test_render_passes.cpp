// SPDX-License-Identifier: MIT
// render's outputs beyond the display picture: EXR holds the scene-linear mean (PNG stays
// display-referred, and each file says which), the AOV passes of `--passes` (Z, N, P, albedo,
// steps and alpha of an analytic sphere against the ray-sphere values), their channel names as
// a compositor reads them (`iinfo -v`), and the errors of a bad `--passes`.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <set>
#include <sstream>
#include <string>

#include "fx/image_io.h"
#include "fx/renderer.h"
#include "render_cli_test.h"

namespace {

using fx::test::RenderCliTest;

// A flat colour, unlit (the albedo itself is the linear colour), under a display transform that
// changes every value: exposure 2, gamma 2.2.
const std::string kFlat = R"({"format": "fxplorer-graph", "version": 1, "output": "render",
  "nodes": [
    {"id": "scene", "type": "sphere", "params": {"radius": 50.0}},
    {"id": "paint", "type": "solid_color", "params": {"color": [0.25, 0.125, 0.0625]}},
    {"id": "render", "type": "render", "params": {"camera_position": [0.0, 0.0, -51.5], "exposure": 2.0, "gamma": 2.2}}],
  "links": [{"from": "scene.out", "to": "render.scene"}, {"from": "paint.out", "to": "render.color"}]})";

class RenderPasses : public RenderCliTest {};

TEST_F(RenderPasses, ExrIsSceneLinearAndPngIsDisplayReferred) {
  const std::string graph = graph_file("flat.json", kFlat);
  ASSERT_EQ(fxplorer("render -q " + graph + " --size 8x8 --samples 2 -o " + path("flat.exr").string()).code, 0);
  ASSERT_EQ(fxplorer("render -q " + graph + " --size 8x8 --samples 2 -o " + path("flat.png").string()).code, 0);
  const fx::Image exr = fx::read_image(path("flat.exr"));
  const fx::Image png = fx::read_image(path("flat.png"));
  // Linear: the albedo as it is (half floats hold these exactly), not exposed or gamma encoded.
  EXPECT_FLOAT_EQ(exr.pixel(3, 4)[0], 0.25f);
  EXPECT_FLOAT_EQ(exr.pixel(3, 4)[1], 0.125f);
  EXPECT_FLOAT_EQ(exr.pixel(3, 4)[2], 0.0625f);
  EXPECT_FLOAT_EQ(exr.pixel(3, 4)[3], 1.0f);
  // Display: (2 * 0.25) ^ (1 / 2.2), in 8 bits.
  EXPECT_NEAR(png.pixel(3, 4)[0], std::pow(0.5, 1.0 / 2.2), 1.0 / 255);
  EXPECT_EQ(fx::read_image_attribute(path("flat.exr"), fx::kValuesAttribute), "scene-linear");
  EXPECT_EQ(fx::read_image_attribute(path("flat.exr"), "oiio:ColorSpace"), "Linear");
  EXPECT_EQ(fx::read_image_attribute(path("flat.png"), fx::kValuesAttribute), "display");
  // The EXR still carries its graph: it renders again.
  EXPECT_TRUE(fx::read_embedded_graph(path("flat.exr")));
  ASSERT_EQ(fxplorer("render -q " + path("flat.exr").string() + " --size 8x8 -o " + path("again.png").string()).code,
            0);
}

// A unit sphere seen from (0, 0, -4), fov 50, an absolute hit threshold: every pass has a closed
// form. Albedo a constant colour, a point light so that the beauty is not the albedo.
const std::string kSphere = R"({"format": "fxplorer-graph", "version": 1, "output": "render",
  "nodes": [
    {"id": "ball", "type": "sphere", "params": {"radius": 1.0}},
    {"id": "paint", "type": "solid_color", "params": {"color": [0.2, 0.4, 0.6]}},
    {"id": "sun", "type": "phong", "params": {"position": [3.0, 4.0, -5.0]}},
    {"id": "render", "type": "render", "params": {"camera_position": [0.0, 0.0, -4.0], "camera_target": [0.0, 0.0, 0.0],
      "fov": 50.0, "threshold": "absolute", "epsilon": 0.00001, "max_steps": 512}}],
  "links": [{"from": "ball.out", "to": "render.scene"}, {"from": "paint.out", "to": "render.color"},
            {"from": "sun.out", "to": "render.light"}]})";

constexpr int kWidth = 48, kHeight = 32, kSamples = 4;
constexpr double kPi = 3.14159265358979323846;

struct Vec3 {
  double x = 0, y = 0, z = 0;
};

// The camera ray of image pixel (x, y) (row 0 at the top) at sample `i`'s jitter, as the glsl
// target traces it: uv = (2 fragCoord - resolution) / height, direction (uv, focal) (the basis
// looking down +z is the identity); the distance to the unit sphere, 0 on a miss.
double sphere_hit(int x, int y, int i, Vec3& direction) {
  const auto jitter = fx::sample_jitter(i);
  const double fx_ = x + 0.5 + jitter[0], fy = (kHeight - 1 - y) + 0.5 + jitter[1];
  const double focal = 1.0 / std::tan(50.0 * kPi / 360.0);
  Vec3 d{(2.0 * fx_ - kWidth) / kHeight, (2.0 * fy - kHeight) / kHeight, focal};
  const double length = std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
  direction = {d.x / length, d.y / length, d.z / length};
  const double b = -4.0 * direction.z, h = b * b - 15.0;  // |o|^2 - r^2 = 15
  return h < 0.0 ? 0.0 : -b - std::sqrt(h);
}

TEST_F(RenderPasses, PassesOfASphereAreTheRaySphereValues) {
  const std::string graph = graph_file("sphere.json", kSphere);
  const std::string out = path("sphere.exr").string();
  const auto run =
      fxplorer("render -q " + graph + " --size " + std::to_string(kWidth) + "x" + std::to_string(kHeight) +
               " --samples " + std::to_string(kSamples) + " --passes beauty,z,n,albedo,p,steps,alpha -o " + out);
  ASSERT_EQ(run.code, 0) << run.err;
  const fx::ImageChannels image = fx::read_image_channels(out);
  ASSERT_EQ(image.width, kWidth);
  std::map<std::string, int> at;
  for (const char* name : {"R", "G", "B", "A", "Z", "N.X", "N.Y", "N.Z", "albedo.R", "albedo.G", "albedo.B", "P.X",
                           "P.Y", "P.Z", "steps.Y"}) {
    at[name] = image.find(name);
    ASSERT_GE(at[name], 0) << "channel " << name;
  }
  EXPECT_EQ(image.names.size(), 15u) << "one A, for the beauty and the alpha pass";
  int inside = 0, edge = 0, outside = 0, on_sphere = 0;
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      // What the samples of this pixel see: hits, and the means of depth, position, normal over them.
      int hits = 0;
      double depth = 0.0;
      Vec3 p;
      for (int i = 0; i < kSamples; ++i) {
        Vec3 d;
        const double t = sphere_hit(x, y, i, d);
        if (t <= 0.0) continue;
        ++hits;
        depth += t * d.z;  // along the view axis
        p = {p.x + d.x * t, p.y + d.y * t, p.z - 4.0 + d.z * t};
      }
      const double alpha = image.at(x, y, at["A"]);
      const std::string where = std::to_string(x) + "," + std::to_string(y);
      if (hits == 0) {
        ++outside;
        EXPECT_EQ(alpha, 0.0) << where;
        EXPECT_EQ(image.at(x, y, at["Z"]), fx::kMissDepth) << where;
        EXPECT_EQ(image.at(x, y, at["N.Z"]), 0.0f) << where;
        EXPECT_EQ(image.at(x, y, at["steps.Y"]), 0.0f) << where << ": a ray that misses the bound takes no step";
        continue;
      }
      EXPECT_NEAR(alpha, double(hits) / kSamples, 1e-3) << where;
      if (hits < kSamples) {
        ++edge;
        continue;  // the march's hit threshold decides grazing rays: compare where every sample hits
      }
      ++inside;
      EXPECT_NEAR(image.at(x, y, at["Z"]), depth / hits, 2e-4) << where;
      const double px = image.at(x, y, at["P.X"]), py = image.at(x, y, at["P.Y"]), pz = image.at(x, y, at["P.Z"]);
      EXPECT_NEAR(px, p.x / hits, 2e-4) << where;
      EXPECT_NEAR(py, p.y / hits, 2e-4) << where;
      EXPECT_NEAR(pz, p.z / hits, 2e-4) << where;
      // On the sphere where the pixel's samples hit close together; towards the rim their mean
      // lies inside it by as much as the analytic mean does.
      const double plen = std::sqrt(p.x * p.x + p.y * p.y + p.z * p.z);
      EXPECT_NEAR(std::sqrt(px * px + py * py + pz * pz), plen / hits, 2e-4) << where << ": P lies on the sphere";
      if (plen / hits > 0.999) ++on_sphere;
      // The unit sphere's normal is its point; the mean of the samples' normals, renormalised.
      const double nx = image.at(x, y, at["N.X"]), ny = image.at(x, y, at["N.Y"]), nz = image.at(x, y, at["N.Z"]);
      // Float differences of the field: within about a degree.
      EXPECT_GT((nx * p.x + ny * p.y + nz * p.z) / plen, 0.9998) << where;
      EXPECT_NEAR(image.at(x, y, at["albedo.R"]), 0.2, 1e-3) << where;
      EXPECT_NEAR(image.at(x, y, at["albedo.G"]), 0.4, 1e-3) << where;
      EXPECT_NEAR(image.at(x, y, at["albedo.B"]), 0.6, 1e-3) << where;
      // The march starts at the sphere's own bound, so a hit takes a step or two.
      EXPECT_GE(image.at(x, y, at["steps.Y"]), 0.0f) << where;
      EXPECT_LE(image.at(x, y, at["steps.Y"]), 8.0f) << where;
      EXPECT_EQ(alpha, 1.0) << where;
    }
  EXPECT_GT(inside, 100);
  EXPECT_GT(on_sphere, 100) << "pixels whose P is on the sphere within 1e-3";
  EXPECT_GT(edge, 20) << "an anti-aliased rim of fractional alpha";
  EXPECT_GT(outside, 500);
  // The beauty is lit, not the albedo: the side facing the light (up, left) is brighter.
  EXPECT_GT(image.at(18, 11, at["R"]), image.at(30, 21, at["R"]));
}

TEST_F(RenderPasses, IinfoListsTheCompositorChannelNames) {
  const std::string out = path("sphere.exr").string();
  ASSERT_EQ(fxplorer("render -q " + graph_file("sphere.json", kSphere) +
                     " --size 8x8 --samples 1 --passes beauty,z,n,albedo,p,steps,alpha -o " + out)
                .code,
            0);
  if (std::system("command -v iinfo > /dev/null 2>&1") != 0) {
    // scripts/install-deps.sh installs it: in CI its absence is a failure, not a skip.
    if (std::getenv("CI") != nullptr) FAIL() << "iinfo (openimageio-tools) is missing; run scripts/install-deps.sh";
    GTEST_SKIP() << "iinfo (openimageio-tools) is not installed";
  }
  const std::string listing = path("iinfo.txt").string();
  ASSERT_EQ(std::system(("iinfo -v \"" + out + "\" > \"" + listing + "\" 2>&1").c_str()), 0);
  const std::string text = fx::test::read_file_bytes(listing);
  const size_t at = text.find("channel list:");
  ASSERT_NE(at, std::string::npos) << text;
  // "channel list: R (half), G (half), ..., Z (float), ...": the names between the commas.
  std::set<std::string> channels;
  std::stringstream list(text.substr(at + 13, text.find('\n', at) - at - 13));
  for (std::string item; std::getline(list, item, ',');) {
    const size_t begin = item.find_first_not_of(' ');
    channels.insert(item.substr(begin, item.find(" (", begin) - begin));
  }
  for (const char* name : {"R", "G", "B", "A", "Z", "N.X", "N.Y", "N.Z", "albedo.R", "albedo.G", "albedo.B", "P.X",
                           "P.Y", "P.Z", "steps.Y"})
    EXPECT_EQ(channels.count(name), 1u) << name << " in " << text.substr(at, text.find('\n', at) - at);
  EXPECT_NE(text.find("fxplorer:values: \"scene-linear\""), std::string::npos) << text;
}

TEST_F(RenderPasses, BadPassesAreOneLineExitTwo) {
  const std::string graph = graph_file("sphere.json", kSphere);
  const auto bad = fxplorer("render -q " + graph + " --size 8x8 --passes beauty,depth -o " + path("x.exr").string());
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("'depth'"), std::string::npos) << bad.err;
  EXPECT_NE(bad.err.find("beauty, z, n, albedo, p, steps, alpha"), std::string::npos) << bad.err;
  EXPECT_EQ(std::count(bad.err.begin(), bad.err.end(), '\n'), 1) << bad.err;
  // A PNG holds no passes: refused before rendering, nothing written.
  const auto png = fxplorer("render -q " + graph + " --size 8x8 --passes beauty,z -o " + path("x.png").string());
  EXPECT_EQ(png.code, 2);
  EXPECT_NE(png.err.find("only an EXR"), std::string::npos) << png.err;
  EXPECT_FALSE(std::filesystem::exists(path("x.exr")));
  EXPECT_FALSE(std::filesystem::exists(path("x.png")));
}

}  // namespace
