#pragma once
// Evaluates the scene's distance field at a few points on the GPU (a tiny program built from the
// generated shader with its own main), so the fly speed can follow the distance to the surface
// and F can frame the fractal. Needs the viewer's GL context current.
#include <array>
#include <map>
#include <string>
#include <vector>

#include "fx/codegen.h"

namespace fx::viewer {

class DistanceProbe {
 public:
  static constexpr int kPoints = 256;  // per draw; more points take more draws
  DistanceProbe() = default;
  ~DistanceProbe();
  DistanceProbe(const DistanceProbe&) = delete;
  DistanceProbe& operator=(const DistanceProbe&) = delete;

  // Rebuilds for a new shader; false (and the probe unusable) if it fails to compile.
  bool set_shader(const GeneratedShader& shader);
  void set_param(const std::string& uniform, const std::vector<double>& value);
  // Distances at the points, in order; empty when the probe is unusable.
  std::vector<float> distances(const std::vector<std::array<double, 3>>& points);

 private:
  unsigned program_ = 0, framebuffer_ = 0, texture_ = 0, points_texture_ = 0, vertex_array_ = 0;
  std::map<std::string, std::pair<ParamType, std::vector<double>>> params_;
  void release_program();
  void draw_batch(const std::array<double, 3>* points, int n, std::vector<float>& out);
};

}  // namespace fx::viewer
