// SPDX-License-Identifier: MIT
#pragma once
// Evaluates a graph's distance field at a few points on the GPU, through the codegen's `probe`
// target (fx/codegen_targets.h): the viewer's fly speed follows the distance to the surface and
// F frames the fractal with it. Needs a GL 4.5 context current (the viewer's, or a
// HeadlessGlContext); draws save and restore the GL state they touch.
#include <array>
#include <map>
#include <string>
#include <vector>

#include "fx/codegen.h"

namespace fx {

class DistanceProbe {
 public:
  static constexpr int kPoints = 256;  // per draw; more points take more draws
  DistanceProbe() = default;
  ~DistanceProbe();
  DistanceProbe(const DistanceProbe&) = delete;
  DistanceProbe& operator=(const DistanceProbe&) = delete;

  // Rebuilds for a graph (its Target::Probe shader, params at the graph's values); false (and
  // the probe unusable) when the graph does not generate or the driver refuses the program.
  bool set_graph(const Graph& graph, const NodeLibrary& library);
  // A param's uniform (u_<node>_<param>, the same in every target), for the next draws.
  void set_param(const std::string& uniform, const std::vector<double>& value);
  // Distances at the points, in order; empty when the probe is unusable.
  std::vector<float> distances(const std::vector<std::array<double, 3>>& points);
  // Programs linked so far: set_graph of a graph whose probe shader is the same program (its
  // uniform defaults aside) links none.
  long long linked_programs() const { return links_; }

 private:
  unsigned program_ = 0, framebuffer_ = 0, texture_ = 0, points_texture_ = 0, vertex_array_ = 0;
  std::map<std::string, std::vector<double>> params_;
  std::string source_;  // of program_: a graph whose probe shader is the same program keeps it
  long long links_ = 0;
  void release_program();
  void draw_batch(const std::array<double, 3>* points, int n, std::vector<float>& out);
};

}  // namespace fx
