// SPDX-License-Identifier: MIT
#pragma once
// Helpers shared by the plain-main benchmarks (bench_raymarch, bench_scenes, bench_cone).
#include <time.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace fx::bench {

inline std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path.string());
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// CPU time of the whole process in ms (llvmpipe's threads draw in it): on a machine shared with
// other builds it measures the work, where wall time measures the neighbours too.
inline double cpu_ms() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return 1e3 * double(t.tv_sec) + 1e-6 * double(t.tv_nsec);
}

inline double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// The value after option argv[i] (advancing i); a missing one ends the program with exit 2.
inline std::string next_arg(int argc, char** argv, int& i) {
  if (i + 1 >= argc) {
    std::fprintf(stderr, "%s needs a value\n", argv[i]);
    std::exit(2);
  }
  return argv[++i];
}

// The options bench_scenes and bench_cone share: --frames N, --size WxH, --scene NAME.
struct SceneOptions {
  int frames = 5;
  int width = 640, height = 360;
  std::string only;  // one scene's name, or all
};

// Reads argv[i] (and its value) into `o` when it is one of those; false when it is not.
inline bool scene_option(int argc, char** argv, int& i, SceneOptions& o) {
  const std::string a = argv[i];
  if (a == "--frames") o.frames = std::max(1, std::stoi(next_arg(argc, argv, i)));
  else if (a == "--size") std::sscanf(next_arg(argc, argv, i).c_str(), "%dx%d", &o.width, &o.height);
  else if (a == "--scene") o.only = next_arg(argc, argv, i);
  else return false;
  return true;
}

// The scene names (file stems) of the graphs in `dir`, sorted.
inline std::vector<std::string> scene_names(const std::filesystem::path& dir) {
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(dir))
    if (entry.path().extension() == ".json") names.push_back(entry.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace fx::bench
