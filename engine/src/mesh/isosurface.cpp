// SPDX-License-Identifier: MIT
// Streamed isosurface extraction: cubes split into six tetrahedra (Freudenthal), two slices of
// samples and the edge -> vertex maps of two slices at a time.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "fx/mesh.h"

namespace fx {

MeshGrid make_mesh_grid(const Box3& bounds, int resolution) {
  if (resolution < 1) throw std::invalid_argument("mesh resolution must be at least 1");
  MeshGrid grid;
  double longest = 0.0;
  for (size_t a = 0; a < 3; ++a) {
    if (!(bounds.max[a] > bounds.min[a])) throw std::invalid_argument("mesh bounds must have min < max on every axis");
    longest = std::max(longest, bounds.max[a] - bounds.min[a]);
  }
  grid.step = longest / resolution;
  for (size_t a = 0; a < 3; ++a) {
    const double extent = bounds.max[a] - bounds.min[a];
    const int cells = std::clamp(static_cast<int>(std::ceil(extent / grid.step - 1e-9)), 1, resolution);
    grid.cells[a] = cells;
    // Centre the (slightly larger) grid on the box.
    grid.origin[a] = 0.5 * (bounds.min[a] + bounds.max[a]) - 0.5 * cells * grid.step;
  }
  return grid;
}

std::uint64_t mesh_memory_estimate(int resolution) {
  const std::uint64_t n = static_cast<std::uint64_t>(resolution) + 1;
  const std::uint64_t plane = n * n;
  // Two slices of floats, the read-back, 3 + 3 in-plane and 4 crossing edge maps of int32.
  const std::uint64_t working = plane * (2 * 4 + 4 + 10 * 4);
  // A fractal's surface: ~24 N^2 vertices (the Mandelbulb at N = 256 has 23 N^2), each 48 bytes
  // with normal and colour plus ~6 indices (24 bytes), held as the mesh and again as the file,
  // with half again for the vectors' growth.
  const std::uint64_t vertices = 24 * plane;
  const std::uint64_t mesh = vertices * (48 + 24) * 3;
  return working + mesh + (64ull << 20);  // + the GL context and program
}

namespace {

// Edge directions from a grid point, as corner bit masks (x = 1, y = 2, z = 4): the three axes,
// the three face diagonals and the main diagonal of the Freudenthal split.
// In-plane directions (no z bit) index the plane maps 0..2; crossing ones the cross maps 0..3.
constexpr int plane_slot(int dir) { return dir - 1; }  // 1, 2, 3 -> 0, 1, 2
constexpr int cross_slot(int dir) { return dir - 4; }  // 4..7 -> 0..3

// The six tetrahedra of a cube: 0 -> e_a -> e_a + e_b -> 7 for every order of the axes. Every
// edge joins a corner to one whose bits include it, so it is (lower corner, direction).
constexpr int kTetrahedra[6][4] = {{0, 1, 3, 7}, {0, 1, 5, 7}, {0, 2, 3, 7}, {0, 2, 6, 7}, {0, 4, 5, 7}, {0, 4, 6, 7}};

class Extractor {
 public:
  Extractor(const MeshGrid& grid) : grid_(grid), nx_(grid.points(0)), ny_(grid.points(1)) {
    const size_t plane = static_cast<size_t>(nx_) * static_cast<size_t>(ny_);
    for (auto& p : plane_maps_) p.assign(3 * plane, -1);
    cross_map_.assign(4 * plane, -1);
    slices_[0].resize(plane);
    slices_[1].resize(plane);
  }

  void run(const FieldSliceFn& slice, const MeshProgressFn& progress) {
    const int nz = grid_.points(2);
    const auto started = std::chrono::steady_clock::now();
    MeshProgress p;
    p.slices = nz;
    load(slice, 0, slices_[0]);
    report(progress, p, 1, started);
    for (int k = 0; k + 1 < nz; ++k) {
      load(slice, k + 1, slices_[1]);
      layer(k);
      std::swap(slices_[0], slices_[1]);
      std::swap(plane_maps_[0], plane_maps_[1]);
      std::fill(plane_maps_[1].begin(), plane_maps_[1].end(), -1);
      std::fill(cross_map_.begin(), cross_map_.end(), -1);
      report(progress, p, k + 2, started);
    }
  }

  Mesh take() { return std::move(mesh_); }

 private:
  static void report(const MeshProgressFn& progress, MeshProgress& p, int done,
                     std::chrono::steady_clock::time_point started) {
    if (!progress) return;
    p.slice = done;
    p.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    progress(p);
  }

  // Reads slice k, makes every value finite and the grid's outer faces outside (so the surface
  // is closed: a solid that leaves the box is capped on its faces).
  void load(const FieldSliceFn& slice, int k, std::vector<float>& values) {
    values.assign(values.size(), 1.0f);
    slice(k, values);
    const size_t expected = static_cast<size_t>(nx_) * static_cast<size_t>(ny_);
    if (values.size() != expected) throw std::logic_error("field slice of the wrong size");
    const bool outer = k == 0 || k == grid_.cells[2];
    constexpr float kOutside = 1e-7f;
    for (int j = 0; j < ny_; ++j) {
      for (int i = 0; i < nx_; ++i) {
        float& v = values[static_cast<size_t>(j) * static_cast<size_t>(nx_) + static_cast<size_t>(i)];
        if (std::isnan(v)) v = 1e30f;  // no answer counts as far outside
        v = std::clamp(v, -1e30f, 1e30f);
        if ((outer || i == 0 || j == 0 || i == nx_ - 1 || j == ny_ - 1) && v < kOutside) v = kOutside;
      }
    }
  }

  float value(int i, int j, int corner) const {
    const auto& s = slices_[corner >> 2];
    return s[static_cast<size_t>(j + ((corner >> 1) & 1)) * static_cast<size_t>(nx_) +
             static_cast<size_t>(i + (corner & 1))];
  }

  // The vertex on the edge from corner `lower` to corner `upper` (lower's bits within upper's)
  // of the cube at (i, j, k), made on first use.
  std::uint32_t vertex(int i, int j, int k, int lower, int upper, float dl, float du) {
    const int gi = i + (lower & 1), gj = j + ((lower >> 1) & 1), gk_off = lower >> 2;
    const int dir = upper ^ lower;
    const size_t plane = static_cast<size_t>(nx_) * static_cast<size_t>(ny_);
    const size_t cell = static_cast<size_t>(gj) * static_cast<size_t>(nx_) + static_cast<size_t>(gi);
    std::int32_t* slot;
    if (dir & 4) slot = &cross_map_[static_cast<size_t>(cross_slot(dir)) * plane + cell];
    else slot = &plane_maps_[static_cast<size_t>(gk_off)][static_cast<size_t>(plane_slot(dir)) * plane + cell];
    if (*slot >= 0) return static_cast<std::uint32_t>(*slot);
    double t = static_cast<double>(dl) / (static_cast<double>(dl) - static_cast<double>(du));
    if (!std::isfinite(t)) t = 0.5;
    t = std::clamp(t, 0.0, 1.0);
    const int g[3] = {gi, gj, k + gk_off};
    for (int a = 0; a < 3; ++a) {
      const double offset = (dir >> a) & 1;
      mesh_.positions.push_back(
          static_cast<float>(grid_.origin[static_cast<size_t>(a)] + grid_.step * (g[a] + t * offset)));
    }
    const auto index = static_cast<std::uint32_t>(mesh_.positions.size() / 3 - 1);
    *slot = static_cast<std::int32_t>(index);
    return index;
  }

  static void corner_xyz(int c, double out[3]) {
    out[0] = c & 1;
    out[1] = (c >> 1) & 1;
    out[2] = (c >> 2) & 1;
  }

  // Whether the polygon through the midpoints of `edges` (pairs of corners), in that order,
  // faces along `outward`. Midpoints make this independent of the field values (never
  // degenerate).
  static bool faces(const int (*edges)[2], double outward[3]) {
    double m[3][3];
    for (int e = 0; e < 3; ++e) {
      double a[3], b[3];
      corner_xyz(edges[e][0], a);
      corner_xyz(edges[e][1], b);
      for (int c = 0; c < 3; ++c) m[e][c] = 0.5 * (a[c] + b[c]);
    }
    const double u[3] = {m[1][0] - m[0][0], m[1][1] - m[0][1], m[1][2] - m[0][2]};
    const double v[3] = {m[2][0] - m[0][0], m[2][1] - m[0][1], m[2][2] - m[0][2]};
    const double n[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
    return n[0] * outward[0] + n[1] * outward[1] + n[2] * outward[2] > 0.0;
  }

  void triangle(std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    mesh_.indices.push_back(a);
    mesh_.indices.push_back(b);
    mesh_.indices.push_back(c);
  }

  double distance2(std::uint32_t a, std::uint32_t b) const {
    double s = 0.0;
    for (size_t c = 0; c < 3; ++c) {
      const double d = mesh_.positions[3 * a + c] - mesh_.positions[3 * b + c];
      s += d * d;
    }
    return s;
  }

  void tetrahedron(int i, int j, int k, const int corners[4], const float d[4]) {
    int inside[4], outside[4], ni = 0, no = 0;
    for (int c = 0; c < 4; ++c) (d[c] < 0.0f ? inside[ni++] : outside[no++]) = c;
    if (ni == 0 || no == 0) return;
    // From the inside corners' centroid to the outside ones': the way the surface faces.
    double outward[3] = {0, 0, 0};
    for (int c = 0; c < 4; ++c) {
      double xyz[3];
      corner_xyz(corners[c], xyz);
      const double w = d[c] < 0.0f ? -1.0 / ni : 1.0 / no;
      for (int a = 0; a < 3; ++a) outward[a] += w * xyz[a];
    }
    // Tetrahedron corner indices are ascending in the Kuhn chain, so (min, max) is (lower, upper).
    auto edge_vertex = [&](int p, int q) {
      const int lo = std::min(p, q), hi = std::max(p, q);
      return vertex(i, j, k, corners[lo], corners[hi], d[lo], d[hi]);
    };
    if (ni == 1 || no == 1) {
      const int apex = ni == 1 ? inside[0] : outside[0];
      const int* others = ni == 1 ? outside : inside;
      int edges[3][2];
      for (int e = 0; e < 3; ++e) {
        edges[e][0] = corners[apex];
        edges[e][1] = corners[others[e]];
      }
      std::uint32_t v[3];
      for (int e = 0; e < 3; ++e) v[e] = edge_vertex(apex, others[e]);
      if (faces(edges, outward)) triangle(v[0], v[1], v[2]);
      else triangle(v[0], v[2], v[1]);
      return;
    }
    // Two in, two out: the quad through edges (i0,o0), (i0,o1), (i1,o1), (i1,o0).
    const int pairs[4][2] = {
        {inside[0], outside[0]}, {inside[0], outside[1]}, {inside[1], outside[1]}, {inside[1], outside[0]}};
    int edges[3][2];
    for (int e = 0; e < 3; ++e) {
      edges[e][0] = corners[pairs[e][0]];
      edges[e][1] = corners[pairs[e][1]];
    }
    std::uint32_t q[4];
    for (int e = 0; e < 4; ++e) q[e] = edge_vertex(pairs[e][0], pairs[e][1]);
    if (!faces(edges, outward)) std::swap(q[1], q[3]);
    // Split along the shorter diagonal.
    if (distance2(q[0], q[2]) <= distance2(q[1], q[3])) {
      triangle(q[0], q[1], q[2]);
      triangle(q[0], q[2], q[3]);
    } else {
      triangle(q[1], q[2], q[3]);
      triangle(q[1], q[3], q[0]);
    }
  }

  void layer(int k) {
    for (int j = 0; j + 1 < ny_; ++j) {
      for (int i = 0; i + 1 < nx_; ++i) {
        float v[8];
        int inside = 0;
        for (int c = 0; c < 8; ++c) {
          v[c] = value(i, j, c);
          inside += v[c] < 0.0f;
        }
        if (inside == 0 || inside == 8) continue;
        for (const auto& tet : kTetrahedra) {
          const float d[4] = {v[tet[0]], v[tet[1]], v[tet[2]], v[tet[3]]};
          tetrahedron(i, j, k, tet, d);
        }
      }
    }
  }

  MeshGrid grid_;
  int nx_, ny_;
  std::vector<float> slices_[2];
  std::vector<std::int32_t> plane_maps_[2];  // in-plane edges of the lower and upper slice
  std::vector<std::int32_t> cross_map_;      // edges from the lower slice to the upper
  Mesh mesh_;
};

}  // namespace

Mesh extract_isosurface(const MeshGrid& grid, const FieldSliceFn& slice, const MeshProgressFn& progress) {
  Extractor extractor(grid);
  extractor.run(slice, progress);
  return extractor.take();
}

}  // namespace fx
