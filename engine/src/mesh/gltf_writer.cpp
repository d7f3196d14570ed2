// glTF 2.0 output through tinygltf (Debian's shared libtinygltf: no implementation macro here).
#include <tiny_gltf.h>

#include <nlohmann/json.hpp>

#include <cstring>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "fx/graph_io.h"
#include "fx/mesh.h"

namespace fx {
namespace {

constexpr int kArrayBuffer = 34962;         // GL_ARRAY_BUFFER
constexpr int kElementArrayBuffer = 34963;  // GL_ELEMENT_ARRAY_BUFFER

void append_bytes(std::vector<unsigned char>& data, const void* src, size_t bytes) {
  const size_t at = data.size();
  data.resize(at + bytes);
  if (bytes > 0) std::memcpy(data.data() + at, src, bytes);
  while (data.size() % 4 != 0) data.push_back(0);  // every view starts 4-byte aligned
}

int add_view(tinygltf::Model& model, const void* src, size_t bytes, int target) {
  tinygltf::BufferView view;
  view.buffer = 0;
  view.byteOffset = model.buffers[0].data.size();
  view.byteLength = bytes;
  view.target = target;
  append_bytes(model.buffers[0].data, src, bytes);
  model.bufferViews.push_back(view);
  return static_cast<int>(model.bufferViews.size() - 1);
}

int add_vec3_accessor(tinygltf::Model& model, const std::vector<float>& values, bool bounds) {
  tinygltf::Accessor accessor;
  accessor.bufferView = add_view(model, values.data(), values.size() * sizeof(float), kArrayBuffer);
  accessor.byteOffset = 0;
  accessor.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
  accessor.type = TINYGLTF_TYPE_VEC3;
  accessor.count = values.size() / 3;
  if (bounds) {
    accessor.minValues.assign(3, std::numeric_limits<double>::infinity());
    accessor.maxValues.assign(3, -std::numeric_limits<double>::infinity());
    for (size_t i = 0; i < values.size(); ++i) {
      accessor.minValues[i % 3] = std::min(accessor.minValues[i % 3], static_cast<double>(values[i]));
      accessor.maxValues[i % 3] = std::max(accessor.maxValues[i % 3], static_cast<double>(values[i]));
    }
  }
  model.accessors.push_back(accessor);
  return static_cast<int>(model.accessors.size() - 1);
}

tinygltf::Model build_model(const Mesh& mesh, const std::string& generator) {
  if (mesh.indices.empty() || mesh.positions.empty()) throw std::invalid_argument("cannot write an empty mesh");
  const size_t n = mesh.vertex_count();
  if ((!mesh.normals.empty() && mesh.normals.size() != 3 * n) || (!mesh.colors.empty() && mesh.colors.size() != 3 * n)) {
    throw std::invalid_argument("mesh attributes of the wrong size");
  }
  tinygltf::Model model;
  model.asset.version = "2.0";
  model.asset.generator = generator;
  model.buffers.emplace_back();
  model.buffers[0].data.reserve(4 * (mesh.positions.size() + mesh.normals.size() + mesh.colors.size() +
                                     mesh.indices.size()) + 16);

  tinygltf::Primitive primitive;
  primitive.mode = TINYGLTF_MODE_TRIANGLES;
  primitive.attributes["POSITION"] = add_vec3_accessor(model, mesh.positions, true);
  if (!mesh.normals.empty()) primitive.attributes["NORMAL"] = add_vec3_accessor(model, mesh.normals, false);
  if (!mesh.colors.empty()) primitive.attributes["COLOR_0"] = add_vec3_accessor(model, mesh.colors, false);

  tinygltf::Accessor indices;
  indices.bufferView = add_view(model, mesh.indices.data(), mesh.indices.size() * sizeof(std::uint32_t),
                                kElementArrayBuffer);
  indices.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
  indices.type = TINYGLTF_TYPE_SCALAR;
  indices.count = mesh.indices.size();
  model.accessors.push_back(indices);
  primitive.indices = static_cast<int>(model.accessors.size() - 1);

  // Vertex colours multiply the base colour; a plain white material keeps them as they are.
  tinygltf::Material material;
  material.name = "fxplorer";
  material.pbrMetallicRoughness.baseColorFactor = {1.0, 1.0, 1.0, 1.0};
  material.pbrMetallicRoughness.metallicFactor = 0.0;
  material.pbrMetallicRoughness.roughnessFactor = 0.8;
  material.doubleSided = false;
  model.materials.push_back(material);
  primitive.material = 0;

  tinygltf::Mesh gltf_mesh;
  gltf_mesh.name = "fxplorer mesh";
  gltf_mesh.primitives.push_back(primitive);
  model.meshes.push_back(gltf_mesh);
  tinygltf::Node node;
  node.mesh = 0;
  node.name = "fxplorer mesh";
  model.nodes.push_back(node);
  tinygltf::Scene scene;
  scene.nodes.push_back(0);
  model.scenes.push_back(scene);
  model.defaultScene = 0;
  return model;
}

std::string serialize(const tinygltf::Model& model, bool binary) {
  tinygltf::TinyGLTF writer;
  std::ostringstream out(std::ios::binary);
  if (!writer.WriteGltfSceneToStream(&model, out, !binary, binary) || !out) {
    throw std::runtime_error("tinygltf could not serialise the mesh");
  }
  return std::move(out).str();
}

}  // namespace

std::string mesh_to_glb(const Mesh& mesh, const std::string& generator) {
  return serialize(build_model(mesh, generator), true);
}

void write_mesh_glb(const Mesh& mesh, const std::filesystem::path& path, const std::string& generator) {
  write_file_atomically(path, mesh_to_glb(mesh, generator));
}

void write_mesh_gltf(const Mesh& mesh, const std::filesystem::path& gltf_path, const std::string& generator) {
  tinygltf::Model model = build_model(mesh, generator);
  std::filesystem::path bin_path = gltf_path;
  bin_path.replace_extension(".bin");
  // tinygltf writes buffers to streams only as data URIs; write the JSON without the data and
  // point the buffer at the .bin instead.
  std::vector<unsigned char> data;
  data.swap(model.buffers[0].data);
  nlohmann::json json = nlohmann::json::parse(serialize(model, false));
  json["buffers"][0] = {{"byteLength", data.size()}, {"uri", bin_path.filename().string()}};
  write_file_atomically(bin_path, std::string_view(reinterpret_cast<const char*>(data.data()), data.size()));
  write_file_atomically(gltf_path, json.dump(2) + "\n");
}

}  // namespace fx
