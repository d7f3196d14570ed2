// SPDX-License-Identifier: MIT
#pragma once
// Mesh export: a graph's distance field sampled on a grid (by the generated Target::Field
// shader, through the current GL context), a streamed isosurface extraction on the CPU and a
// glTF 2.0 writer. Memory grows with the square of the resolution: only two slices of field
// values and the edge -> vertex maps of two slices are held, plus the mesh itself.
#include <array>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "fx/codegen.h"
#include "fx/graph.h"
#include "fx/node_library.h"

namespace fx {

struct Box3 {
  std::array<double, 3> min{-2.0, -2.0, -2.0};
  std::array<double, 3> max{2.0, 2.0, 2.0};
};

// The box searched by automatic bounds when the output node has no bounding volume
// (render's bound_radius is 0 or absent): [-2, 2]^3, which holds every built-in fractal at its
// default scale. Automatic bounds then shrink it to where the field comes near the surface.
inline constexpr Box3 kDefaultMeshBox{};
inline constexpr int kMinMeshResolution = 8;
inline constexpr int kMaxMeshResolution = 4096;

// A grid of cubic cells: `resolution` cells along the box's longest side, as many cells of the
// same size as fit the other sides (at least one). Point (i, j, k) = origin + step * (i, j, k).
struct MeshGrid {
  std::array<double, 3> origin{0, 0, 0};
  double step = 1.0;
  std::array<int, 3> cells{1, 1, 1};
  int points(int axis) const { return cells[static_cast<size_t>(axis)] + 1; }
};
MeshGrid make_mesh_grid(const Box3& bounds, int resolution);

// Indexed triangles with shared vertices. normals and colors are empty or one per vertex.
struct Mesh {
  std::vector<float> positions;        // xyz per vertex
  std::vector<float> normals;          // xyz per vertex, unit length
  std::vector<float> colors;           // linear rgb per vertex, 0..1
  std::vector<std::uint32_t> indices;  // three per triangle, counter-clockwise seen from outside
  size_t vertex_count() const { return positions.size() / 3; }
  size_t triangle_count() const { return indices.size() / 3; }
};

struct MeshProgress {
  int slice = 0;  // slices sampled and extracted
  int slices = 0;
  double seconds = 0.0;
};
using MeshProgressFn = std::function<void(const MeshProgress&)>;

// Fills `values` ((nx+1) * (ny+1) floats, row j at j * (nx+1)) with the field at slice k.
using FieldSliceFn = std::function<void(int k, std::vector<float>& values)>;

// Streamed isosurface of the zero level (inside: d < 0) over `grid`: each cube is split into six
// tetrahedra around its main diagonal (the Freudenthal split, the same in every cube, so faces
// agree between neighbours) and each tetrahedron contributes 0-2 triangles. The result is a
// closed, edge-manifold surface: samples on the grid's outer faces are treated as outside, so a
// surface leaving the box is capped there. Positions only (no normals, colours).
Mesh extract_isosurface(const MeshGrid& grid, const FieldSliceFn& slice, const MeshProgressFn& progress = {});

// Bytes the mesher needs for a cubic grid of `resolution` cells: the slices, the edge maps, the
// GL read-back and a typical fractal surface (about 24 resolution^2 vertices) with its file.
std::uint64_t mesh_memory_estimate(int resolution);

struct MeshSettings {
  int resolution = 256;
  std::optional<Box3> bounds;  // none: automatic (see kDefaultMeshBox)
  bool colors = false;         // vertex colours from the output node's colour input
  double time = 0.0;           // seconds, for animated params
  MeshProgressFn progress;     // called after each slice; keep it cheap
};

struct MeshResult {
  Mesh mesh;
  Box3 bounds;  // the box meshed
  MeshGrid grid;
};

// The box of the output node's hand-set bounding sphere (render: bound_center, bound_radius > 0)
// when it has one, else kDefaultMeshBox. Needs no GL. mesh_graph's automatic bounds start from
// the scene's sphere as the field shader computes it (the render node's fx_scene_bound: this
// hand-set one, or the nodes' automatic bound), then shrink to the surface.
Box3 graph_bounding_box(const Graph& graph, const NodeLibrary& library);

// Samples `graph`'s field (generated as Target::Field) and meshes it. A GL 4.5 core context must
// be current. Throws InputError when the field has no surface in the box, ShaderBuildError when
// the driver rejects the shader, GlError on driver failures.
MeshResult mesh_graph(const Graph& graph, const NodeLibrary& library, const MeshSettings& settings);

// glTF 2.0 through tinygltf: one mesh, one node, one scene; POSITION (with min/max), NORMAL,
// COLOR_0 when present, UNSIGNED_INT indices.
std::string mesh_to_glb(const Mesh& mesh, const std::string& generator);
// A .gltf and its .bin beside it (named after the .gltf), each written atomically.
void write_mesh_gltf(const Mesh& mesh, const std::filesystem::path& gltf_path, const std::string& generator);
void write_mesh_glb(const Mesh& mesh, const std::filesystem::path& path, const std::string& generator);

}  // namespace fx
