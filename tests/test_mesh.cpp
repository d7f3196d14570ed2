// SPDX-License-Identifier: MIT
// Mesh export: the streamed isosurface (closed, on the surface, the right volume), the GL field
// sampler on real graphs, the glTF 2.0 files (parsed here byte by byte) and `fxplorer mesh`'s
// bad-input handling.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "fx/mesh.h"
#include "render_test_support.h"
#include "test_support.h"

namespace {

namespace fs = std::filesystem;
constexpr double kPi = 3.14159265358979323846;

// ---- mesh checks

// Every undirected edge used by exactly two triangles, once in each direction (closed and
// consistently oriented), and no triangle repeating a vertex index.
void expect_closed(const fx::Mesh& mesh) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
  for (size_t t = 0; t < mesh.triangle_count(); ++t) {
    const std::uint32_t* v = &mesh.indices[3 * t];
    ASSERT_TRUE(v[0] != v[1] && v[1] != v[2] && v[0] != v[2]) << "triangle " << t;
    for (int e = 0; e < 3; ++e) ++directed[{v[e], v[(e + 1) % 3]}];
  }
  size_t bad = 0;
  for (const auto& [edge, count] : directed) {
    const auto back = directed.find({edge.second, edge.first});
    if (count != 1 || back == directed.end() || back->second != 1) ++bad;
  }
  EXPECT_EQ(bad, 0u) << "directed edges without exactly one opposite: the surface is open or not manifold";
}

double signed_volume(const fx::Mesh& mesh) {
  double v = 0.0;
  for (size_t t = 0; t < mesh.triangle_count(); ++t) {
    const float* a = &mesh.positions[3 * mesh.indices[3 * t]];
    const float* b = &mesh.positions[3 * mesh.indices[3 * t + 1]];
    const float* c = &mesh.positions[3 * mesh.indices[3 * t + 2]];
    v += (a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) + a[2] * (b[0] * c[1] - b[1] * c[0]));
  }
  return v / 6.0;
}

double box_distance(const float* p, double h) {
  double q[3], outside = 0.0, inside = -1e30;
  for (int a = 0; a < 3; ++a) {
    q[a] = std::abs(p[a]) - h;
    outside += std::max(q[a], 0.0) * std::max(q[a], 0.0);
    inside = std::max(inside, q[a]);
  }
  return std::sqrt(outside) + std::min(inside, 0.0);
}

// ---- the streamed extractor on analytic fields (no GL)

fx::Mesh mesh_function(const fx::MeshGrid& grid, double (*f)(double, double, double)) {
  return fx::extract_isosurface(grid, [&](int k, std::vector<float>& values) {
    for (int j = 0; j < grid.points(1); ++j)
      for (int i = 0; i < grid.points(0); ++i)
        values[static_cast<size_t>(j * grid.points(0) + i)] = static_cast<float>(
            f(grid.origin[0] + grid.step * i, grid.origin[1] + grid.step * j, grid.origin[2] + grid.step * k));
  });
}

TEST(MeshIsosurface, AnalyticSphereIsClosedOnTheSurfaceWithTheRightVolume) {
  const double r = 0.8;
  const fx::MeshGrid grid = fx::make_mesh_grid({{-1, -1, -1}, {1, 1, 1}}, 128);
  const fx::Mesh mesh =
      mesh_function(grid, [](double x, double y, double z) { return std::sqrt(x * x + y * y + z * z) - 0.8; });
  ASSERT_GT(mesh.triangle_count(), 1000u);
  expect_closed(mesh);
  for (size_t v = 0; v < mesh.vertex_count(); ++v) {
    const float* p = &mesh.positions[3 * v];
    ASSERT_NEAR(std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]), r, grid.step) << "vertex " << v;
  }
  const double exact = 4.0 / 3.0 * kPi * r * r * r;
  EXPECT_NEAR(signed_volume(mesh), exact, 0.02 * exact) << "positive: outward facing";
}

TEST(MeshIsosurface, SolidLeavingTheBoxIsCappedClosed) {
  // A slab |z| < 0.3 through the whole box: capped on the box's x and y faces.
  const fx::MeshGrid grid = fx::make_mesh_grid({{-1, -1, -1}, {1, 1, 1}}, 32);
  const fx::Mesh mesh = mesh_function(grid, [](double, double, double z) { return std::abs(z) - 0.3; });
  expect_closed(mesh);
  EXPECT_NEAR(signed_volume(mesh), 2.0 * 2.0 * 0.6, 0.1);
}

TEST(MeshIsosurface, GridKeepsCellsCubic) {
  const fx::MeshGrid grid = fx::make_mesh_grid({{0, 0, 0}, {2, 1, 0.5}}, 64);
  EXPECT_DOUBLE_EQ(grid.step, 2.0 / 64);
  EXPECT_EQ(grid.cells[0], 64);
  EXPECT_EQ(grid.cells[1], 32);
  EXPECT_EQ(grid.cells[2], 16);
  EXPECT_GT(fx::mesh_memory_estimate(2048), fx::mesh_memory_estimate(256) * 32);
}

// ---- graphs through the GL field sampler

std::string graph_with(const std::string& scene, const std::string& color = "") {
  return R"({"format": "fxplorer-graph", "version": 1, "title": "mesh", "output": "render", "nodes": [)" + scene +
         (color.empty() ? "" : ", " + color) + R"(, {"id": "render", "type": "render"}],
    "links": [{"from": "scene.out", "to": "render.scene"})" +
         (color.empty() ? "" : R"(, {"from": "paint.out", "to": "render.color"})") + "]}";
}

fx::MeshResult mesh_json(const std::string& json, fx::MeshSettings settings) {
  fx::test::gl_context();
  const fx::Graph graph = fx::parse_graph(json, "test.json", fx::test::builtin_library());
  return fx::mesh_graph(graph, fx::test::builtin_library(), settings);
}

void expect_unit_normals(const fx::Mesh& mesh) {
  ASSERT_EQ(mesh.normals.size(), mesh.positions.size());
  for (size_t v = 0; v < mesh.vertex_count(); ++v) {
    const float* n = &mesh.normals[3 * v];
    ASSERT_NEAR(std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]), 1.0, 1e-4) << "vertex " << v;
  }
}

TEST(MeshGraph, SphereAtResolution128IsClosedRoundWithTheRightVolume) {
  const double r = 0.75;
  fx::MeshSettings settings;
  settings.resolution = 128;
  const fx::MeshResult result =
      mesh_json(graph_with(R"({"id": "scene", "type": "sphere", "params": {"radius": 0.75}})"), settings);
  const fx::Mesh& mesh = result.mesh;
  ASSERT_GT(mesh.triangle_count(), 1000u);
  expect_closed(mesh);
  // Automatic bounds shrank the default box to the sphere (plus a coarse margin).
  EXPECT_LT(result.bounds.max[0], 1.2);
  EXPECT_GT(result.bounds.max[0], r);
  for (size_t v = 0; v < mesh.vertex_count(); ++v) {
    const float* p = &mesh.positions[3 * v];
    const double len = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    ASSERT_NEAR(len, r, result.grid.step) << "vertex " << v;
    // The field's gradient: radial.
    const float* n = &mesh.normals[3 * v];
    ASSERT_GT((n[0] * p[0] + n[1] * p[1] + n[2] * p[2]) / len, 0.99) << "vertex " << v;
  }
  expect_unit_normals(mesh);
  const double exact = 4.0 / 3.0 * kPi * r * r * r;
  EXPECT_NEAR(signed_volume(mesh), exact, 0.02 * exact);
  EXPECT_TRUE(mesh.colors.empty());
}

TEST(MeshGraph, BoxAtResolution128IsClosedFlatWithTheRightVolume) {
  const double h = 0.6;
  fx::MeshSettings settings;
  settings.resolution = 128;
  const fx::MeshResult result =
      mesh_json(graph_with(R"({"id": "scene", "type": "box", "params": {"size": [0.6, 0.6, 0.6]}})"), settings);
  const fx::Mesh& mesh = result.mesh;
  expect_closed(mesh);
  for (size_t v = 0; v < mesh.vertex_count(); ++v) {
    ASSERT_LE(std::abs(box_distance(&mesh.positions[3 * v], h)), result.grid.step) << "vertex " << v;
  }
  expect_unit_normals(mesh);
  const double exact = 8.0 * h * h * h;
  EXPECT_NEAR(signed_volume(mesh), exact, 0.02 * exact);
}

TEST(MeshGraph, ExplicitBoundsAreUsedAndEmptyFieldsRefused) {
  fx::MeshSettings settings;
  settings.resolution = 16;
  settings.bounds = fx::Box3{{0, 0, 0}, {1, 1, 1}};
  const std::string sphere = graph_with(R"({"id": "scene", "type": "sphere", "params": {"radius": 0.5}})");
  const fx::MeshResult part = mesh_json(sphere, settings);
  expect_closed(part.mesh);  // an octant, capped by the box
  for (float c : part.mesh.positions) EXPECT_GE(c, -1e-6f);
  settings.bounds = fx::Box3{{3, 3, 3}, {4, 4, 4}};
  EXPECT_THROW(mesh_json(sphere, settings), fx::InputError);
}

TEST(MeshGraph, VertexColoursComeFromTheColourNode) {
  fx::MeshSettings settings;
  settings.resolution = 24;
  settings.colors = true;
  const fx::MeshResult result = mesh_json(graph_with(R"({"id": "scene", "type": "sphere", "params": {"radius": 0.5}})",
                                                     R"({"id": "paint", "type": "normal_color"})"),
                                          settings);
  const fx::Mesh& mesh = result.mesh;
  ASSERT_EQ(mesh.colors.size(), mesh.positions.size());
  // A normal-colour node: the colour follows the normal, so it varies over the sphere.
  float lo = 1.0f, hi = 0.0f;
  for (float c : mesh.colors) {
    ASSERT_GE(c, 0.0f);
    ASSERT_LE(c, 1.0f);
    lo = std::min(lo, c), hi = std::max(hi, c);
  }
  EXPECT_GT(hi - lo, 0.5f);
}

// ---- glTF 2.0 structure, checked from the bytes

std::uint32_t u32(const std::string& bytes, size_t at) {
  std::uint32_t v = 0;
  std::memcpy(&v, bytes.data() + at, 4);
  return v;
}

// Checks a glTF document against its binary buffer (the BIN chunk or the .bin): asset version,
// scene -> node -> mesh, accessors inside their views, views inside the buffer, POSITION
// min/max equal to the data, indices below the vertex count. Returns the vertex count.
size_t check_gltf(const nlohmann::json& j, const std::string& bin) {
  EXPECT_EQ(j.at("asset").at("version"), "2.0");
  EXPECT_EQ(j.at("scenes").size(), 1u);
  EXPECT_EQ(j.at("nodes").at(0).at("mesh"), 0);
  const auto& buffers = j.at("buffers");
  EXPECT_EQ(buffers.size(), 1u);
  const size_t buffer_length = buffers.at(0).at("byteLength");
  EXPECT_LE(buffer_length, bin.size());
  EXPECT_GE(buffer_length + 3, bin.size()) << "BIN chunk padded to 4 bytes at most";
  const auto& views = j.at("bufferViews");
  for (const auto& v : views) {
    const size_t offset = v.value("byteOffset", 0), length = v.at("byteLength");
    EXPECT_EQ(v.at("buffer"), 0);
    EXPECT_LE(offset + length, buffer_length);
    EXPECT_EQ(offset % 4, 0u);
  }
  const auto& primitive = j.at("meshes").at(0).at("primitives").at(0);
  EXPECT_EQ(primitive.value("mode", 4), 4);
  const auto& accessors = j.at("accessors");
  auto check_accessor = [&](int index, const std::string& type, int component, size_t count_expected) {
    const auto& a = accessors.at(static_cast<size_t>(index));
    EXPECT_EQ(a.at("type"), type);
    EXPECT_EQ(a.at("componentType"), component);
    const size_t count = a.at("count");
    if (count_expected) {
      EXPECT_EQ(count, count_expected);
    }
    const auto& view = views.at(a.at("bufferView").get<size_t>());
    const size_t per = type == "VEC3" ? 12 : 4;
    EXPECT_LE(a.value("byteOffset", 0) + count * per, view.at("byteLength").get<size_t>());
    return std::pair<size_t, size_t>(view.value("byteOffset", 0) + a.value("byteOffset", 0), count);
  };
  const auto [pos_at, vertices] = check_accessor(primitive.at("attributes").at("POSITION"), "VEC3", 5126, 0);
  EXPECT_GT(vertices, 0u);
  // min/max are required on POSITION and must be the data's bounds.
  const auto& position = accessors.at(primitive.at("attributes").at("POSITION").get<size_t>());
  std::array<float, 3> lo{1e30f, 1e30f, 1e30f}, hi{-1e30f, -1e30f, -1e30f};
  for (size_t v = 0; v < vertices; ++v) {
    for (size_t c = 0; c < 3; ++c) {
      float x;
      std::memcpy(&x, bin.data() + pos_at + 12 * v + 4 * c, 4);
      lo[c] = std::min(lo[c], x), hi[c] = std::max(hi[c], x);
    }
  }
  for (size_t c = 0; c < 3; ++c) {
    EXPECT_FLOAT_EQ(position.at("min").at(c).get<float>(), lo[c]);
    EXPECT_FLOAT_EQ(position.at("max").at(c).get<float>(), hi[c]);
  }
  if (primitive.at("attributes").contains("NORMAL")) {
    const auto [at, n] = check_accessor(primitive.at("attributes").at("NORMAL"), "VEC3", 5126, vertices);
    for (size_t v = 0; v < n; v += 97) {
      float x[3];
      std::memcpy(x, bin.data() + at + 12 * v, 12);
      EXPECT_NEAR(std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]), 1.0, 1e-4);
    }
  }
  if (primitive.at("attributes").contains("COLOR_0")) {
    check_accessor(primitive.at("attributes").at("COLOR_0"), "VEC3", 5126, vertices);
  }
  const auto [idx_at, idx_count] = check_accessor(primitive.at("indices"), "SCALAR", 5125, 0);
  EXPECT_EQ(idx_count % 3, 0u);
  for (size_t i = 0; i < idx_count; ++i) {
    const std::uint32_t index = u32(bin, idx_at + 4 * i);
    if (index >= vertices) {
      ADD_FAILURE() << "index " << index << " >= " << vertices;
      break;
    }
  }
  return vertices;
}

// Parses a .glb: 12-byte header ("glTF", version 2, total length), a JSON chunk, a BIN chunk.
size_t check_glb(const std::string& bytes) {
  EXPECT_GE(bytes.size(), 28u);
  if (bytes.size() < 28) return 0;
  EXPECT_EQ(bytes.substr(0, 4), "glTF");
  EXPECT_EQ(u32(bytes, 4), 2u);
  EXPECT_EQ(u32(bytes, 8), bytes.size());
  const std::uint32_t json_length = u32(bytes, 12);
  EXPECT_EQ(u32(bytes, 16), 0x4E4F534Au) << "JSON chunk";
  EXPECT_EQ(json_length % 4, 0u);
  const size_t bin_header = 20 + json_length;
  EXPECT_LE(bin_header + 8, bytes.size());
  if (bin_header + 8 > bytes.size()) return 0;
  const std::uint32_t bin_length = u32(bytes, bin_header);
  EXPECT_EQ(u32(bytes, bin_header + 4), 0x004E4942u) << "BIN chunk";
  EXPECT_EQ(bin_length % 4, 0u);
  EXPECT_EQ(bin_header + 8 + bin_length, bytes.size());
  const nlohmann::json j = nlohmann::json::parse(bytes.substr(20, json_length));
  EXPECT_FALSE(j.at("buffers").at(0).contains("uri")) << "a GLB's buffer 0 is the BIN chunk";
  return check_gltf(j, bytes.substr(bin_header + 8, bin_length));
}

std::string read_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(MeshGltf, GlbIsStructurallyValid) {
  fx::MeshSettings settings;
  settings.resolution = 20;
  settings.colors = true;
  const fx::MeshResult result = mesh_json(
      graph_with(R"({"id": "scene", "type": "torus"})", R"({"id": "paint", "type": "normal_color"})"), settings);
  const std::string glb = fx::mesh_to_glb(result.mesh, "fxplorer test");
  EXPECT_EQ(check_glb(glb), result.mesh.vertex_count());
}

// ---- the command

class MeshCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           (std::string("fx_mesh_") + ::testing::UnitTest::GetInstance()->current_test_info()->name() + "_" +
            std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    std::ofstream(dir_ / "sphere.json") << graph_with(
        R"({"id": "scene", "type": "sphere", "params": {"radius": 0.5}})");
  }
  void TearDown() override {
    std::error_code ec;
    fs::permissions(dir_ / "locked", fs::perms::owner_all, ec);
    fs::remove_all(dir_);
  }
  int run(const std::string& args) {
    const std::string command = "cd '" + dir_.string() + "' && '" FX_BINARY "' mesh " + args + " >out.txt 2>err.txt";
    const int status = std::system(command.c_str());
    err_ = read_bytes(dir_ / "err.txt");
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  std::vector<std::string> files() const { return fx::test::file_names_in(dir_); }
  fs::path dir_;
  std::string err_;
};

TEST_F(MeshCli, WritesAValidGlbAndGltfWithBin) {
  ASSERT_EQ(run("sphere.json -o out.glb --resolution 24 --colors"), 0) << err_;
  EXPECT_GT(check_glb(read_bytes(dir_ / "out.glb")), 100u);
  EXPECT_EQ(err_.find("\r"), std::string::npos) << "no progress bar when stderr is not a terminal";
  ASSERT_EQ(run("sphere.json -o out.gltf --gltf --resolution 24 --quiet"), 0) << err_;
  EXPECT_TRUE(err_.empty()) << err_;
  const nlohmann::json j = nlohmann::json::parse(read_bytes(dir_ / "out.gltf"));
  EXPECT_EQ(j.at("buffers").at(0).at("uri"), "out.bin");
  EXPECT_GT(check_gltf(j, read_bytes(dir_ / "out.bin")), 100u);
}

TEST_F(MeshCli, BadInputIsExit2WithNoFile) {
  const std::vector<std::string> before = files();
  EXPECT_EQ(run("sphere.json -o out.glb --resolution 4"), 2);
  EXPECT_NE(err_.find("too small"), std::string::npos) << err_;
  EXPECT_EQ(run("sphere.json -o out.glb --resolution 100000"), 2);
  EXPECT_NE(err_.find("needs about"), std::string::npos) << err_;
  EXPECT_NE(err_.find("GiB"), std::string::npos) << err_;
  EXPECT_EQ(run("sphere.json -o out.glb --bounds 1,2,3"), 2);
  EXPECT_NE(err_.find("6 numbers"), std::string::npos) << err_;
  EXPECT_EQ(run("sphere.json -o out.glb --bounds 0,0,0,-1,1,1"), 2);
  EXPECT_EQ(run("sphere.json -o out.obj"), 2);
  EXPECT_EQ(run("missing.json -o out.glb"), 2);
  // Empty field: no surface in the box.
  EXPECT_EQ(run("sphere.json -o out.glb --resolution 16 --bounds 2,2,2,3,3,3"), 2);
  EXPECT_NE(err_.find("no surface"), std::string::npos) << err_;
  // Unwritable paths.
  EXPECT_EQ(run("sphere.json -o no/such/folder/out.glb --resolution 16"), 2);
  EXPECT_NE(err_.find("does not exist"), std::string::npos) << err_;
  fs::create_directories(dir_ / "folder.glb");
  EXPECT_EQ(run("sphere.json -o folder.glb --resolution 16"), 2);
  EXPECT_NE(err_.find("folder, not a file"), std::string::npos) << err_;
  fs::remove(dir_ / "folder.glb");
  fs::create_directories(dir_ / "locked");
  fs::permissions(dir_ / "locked", fs::perms::owner_read | fs::perms::owner_exec);
  if (::access((dir_ / "locked").c_str(), W_OK) != 0) {  // root can write anywhere
    EXPECT_EQ(run("sphere.json -o locked/out.glb --resolution 16"), 2);
    EXPECT_TRUE(fs::is_empty(dir_ / "locked"));
  }
  fs::permissions(dir_ / "locked", fs::perms::owner_all);
  fs::remove(dir_ / "locked");
  std::vector<std::string> after = files();
  std::erase_if(after, [](const std::string& f) { return f == "out.txt" || f == "err.txt"; });
  std::vector<std::string> expected = before;
  std::erase_if(expected, [](const std::string& f) { return f == "out.txt" || f == "err.txt"; });
  EXPECT_EQ(after, expected) << "no partial or temporary file left behind";
}

}  // namespace
