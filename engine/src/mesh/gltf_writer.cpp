// SPDX-License-Identifier: MIT
// glTF 2.0 output: the model and its JSON through tinygltf (Debian's shared libtinygltf: no
// implementation macro here); the GLB container and the .bin assembled from the mesh directly.
#include <tiny_gltf.h>

#include <nlohmann/json.hpp>

#include <cctype>
#include <cstdio>
#include <cstring>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "fx/atomic_write.h"
#include "fx/mesh.h"

namespace fx {
namespace {

constexpr int kArrayBuffer = 34962;         // GL_ARRAY_BUFFER
constexpr int kElementArrayBuffer = 34963;  // GL_ELEMENT_ARRAY_BUFFER

// The binary buffer, described rather than copied: the pieces of the mesh's arrays in order,
// each padded to 4 bytes, so the file is assembled from the mesh in one pass (one copy of the
// data in memory, not the three a tinygltf buffer, its BIN chunk and a stream would take).
struct BinaryLayout {
  std::vector<std::pair<const void*, size_t>> pieces;
  size_t length = 0;
};

size_t padded(size_t n) { return (n + 3) / 4 * 4; }

int add_view(tinygltf::Model& model, BinaryLayout& layout, const void* src, size_t bytes, int target) {
  tinygltf::BufferView view;
  view.buffer = 0;
  view.byteOffset = layout.length;
  view.byteLength = bytes;
  view.target = target;
  layout.pieces.emplace_back(src, bytes);
  layout.length += padded(bytes);
  model.bufferViews.push_back(view);
  return static_cast<int>(model.bufferViews.size() - 1);
}

void append_binary(std::string& out, const BinaryLayout& layout) {
  for (const auto& [src, bytes] : layout.pieces) {
    out.append(static_cast<const char*>(src), bytes);
    out.append(padded(bytes) - bytes, '\0');
  }
}

int add_vec3_accessor(tinygltf::Model& model, BinaryLayout& layout, const std::vector<float>& values, bool bounds) {
  tinygltf::Accessor accessor;
  accessor.bufferView = add_view(model, layout, values.data(), values.size() * sizeof(float), kArrayBuffer);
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

tinygltf::Model build_model(const Mesh& mesh, const std::string& generator, BinaryLayout& layout) {
  if (mesh.indices.empty() || mesh.positions.empty()) throw std::invalid_argument("cannot write an empty mesh");
  const size_t n = mesh.vertex_count();
  if ((!mesh.normals.empty() && mesh.normals.size() != 3 * n) ||
      (!mesh.colors.empty() && mesh.colors.size() != 3 * n)) {
    throw std::invalid_argument("mesh attributes of the wrong size");
  }
  tinygltf::Model model;
  model.asset.version = "2.0";
  model.asset.generator = generator;
  model.buffers.emplace_back();  // its data stays empty: see BinaryLayout

  tinygltf::Primitive primitive;
  primitive.mode = TINYGLTF_MODE_TRIANGLES;
  primitive.attributes["POSITION"] = add_vec3_accessor(model, layout, mesh.positions, true);
  if (!mesh.normals.empty()) primitive.attributes["NORMAL"] = add_vec3_accessor(model, layout, mesh.normals, false);
  if (!mesh.colors.empty()) primitive.attributes["COLOR_0"] = add_vec3_accessor(model, layout, mesh.colors, false);

  tinygltf::Accessor indices;
  indices.bufferView =
      add_view(model, layout, mesh.indices.data(), mesh.indices.size() * sizeof(std::uint32_t), kElementArrayBuffer);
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

// tinygltf's JSON for the model, with buffer 0 described by `buffer` (tinygltf would write the
// empty data as a data URI).
nlohmann::json model_json(const tinygltf::Model& model, nlohmann::json buffer) {
  tinygltf::TinyGLTF writer;
  std::ostringstream out;
  if (!writer.WriteGltfSceneToStream(&model, out, false, false) || !out) {
    throw std::runtime_error("tinygltf could not serialise the mesh");
  }
  nlohmann::json json = nlohmann::json::parse(out.str());
  json["buffers"][0] = std::move(buffer);
  return json;
}

// A relative URI reference for a file name: RFC 3986 unreserved characters as they are, the
// rest percent-encoded (spaces, '#', '%', non-ASCII).
std::string uri_escape(const std::string& name) {
  std::string out;
  for (unsigned char c : name) {
    if (std::isalnum(c) || c == '-' || c == '.' || c == '_' || c == '~') {
      out += static_cast<char>(c);
    } else {
      char hex[4];
      std::snprintf(hex, sizeof hex, "%%%02X", c);
      out += hex;
    }
  }
  return out;
}

void put_u32(std::string& out, std::uint32_t v) {
  char bytes[4];
  std::memcpy(bytes, &v, 4);  // glTF is little-endian, as is every machine fxplorer builds on
  out.append(bytes, 4);
}

}  // namespace

std::string mesh_to_glb(const Mesh& mesh, const std::string& generator) {
  BinaryLayout layout;
  const tinygltf::Model model = build_model(mesh, generator, layout);
  std::string json = model_json(model, {{"byteLength", layout.length}}).dump();
  json.append(padded(json.size()) - json.size(), ' ');  // the JSON chunk pads with spaces
  const size_t total = 12 + 8 + json.size() + 8 + layout.length;
  if (total > 0xFFFFFFFFull) throw std::runtime_error("the mesh is too large for a .glb (4 GiB); use --gltf");
  std::string out;
  out.reserve(total);
  out.append("glTF", 4);
  put_u32(out, 2);
  put_u32(out, static_cast<std::uint32_t>(total));
  put_u32(out, static_cast<std::uint32_t>(json.size()));
  put_u32(out, 0x4E4F534Au);  // "JSON"
  out += json;
  put_u32(out, static_cast<std::uint32_t>(layout.length));
  put_u32(out, 0x004E4942u);  // "BIN\0"
  append_binary(out, layout);
  return out;
}

void write_mesh_glb(const Mesh& mesh, const std::filesystem::path& path, const std::string& generator) {
  write_file_atomically(path, mesh_to_glb(mesh, generator));
}

void write_mesh_gltf(const Mesh& mesh, const std::filesystem::path& gltf_path, const std::string& generator) {
  BinaryLayout layout;
  const tinygltf::Model model = build_model(mesh, generator, layout);
  std::filesystem::path bin_path = gltf_path;
  bin_path.replace_extension(".bin");
  const nlohmann::json json =
      model_json(model, {{"byteLength", layout.length}, {"uri", uri_escape(bin_path.filename().string())}});
  {
    std::string bin;
    bin.reserve(layout.length);
    append_binary(bin, layout);
    write_file_atomically(bin_path, bin);
  }
  write_file_atomically(gltf_path, json.dump(2) + "\n");
}

}  // namespace fx
