// SPDX-License-Identifier: MIT
#include "thumbnail_render.h"

#include <fstream>
#include <iterator>

#include "fx/image_io.h"
#include "model/library_index.h"

namespace fx::cli {
namespace fs = std::filesystem;

namespace {
// A thumbnail PNG is a few tens of kilobytes; a cached file far larger is not one of ours.
constexpr std::uintmax_t kMaxThumbnailBytes = 8u << 20;
}  // namespace

std::optional<Image> read_cached_thumbnail(const fs::path& path, int width, int height) {
  std::error_code ec;
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec || size > kMaxThumbnailBytes) return std::nullopt;
  std::ifstream in(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (!editor::png_header_matches(bytes, width, height)) return std::nullopt;
  try {
    Image image = read_image(path);
    if (image.width != width || image.height != height) return std::nullopt;
    return image;
  } catch (const std::exception&) {
    return std::nullopt;  // corrupt past its header: rendered again
  }
}

void write_thumbnail(const Image& image, const fs::path& path, const std::string& graph_json) {
  std::error_code ec;
  fs::create_directories(path.parent_path(), ec);
  ImageMetadata metadata;
  metadata.graph_json = graph_json;
  write_image(image, path, ImageFormat::Png, metadata);
}

GeneratedShader thumbnail_shader(const Graph& graph, const NodeLibrary& library) {
  return generate_shader(graph, library, {Target::Glsl, true});
}

void make_opaque(Image& image) {
  for (size_t i = 3; i < image.rgba.size(); i += 4) image.rgba[i] = 1.0f;
}

Image render_thumbnail(Renderer& renderer, const Graph& graph, const NodeLibrary& library, int width, int height,
                       int samples) {
  RenderJob job(renderer, thumbnail_settings(graph, library, width, height, samples));
  while (!job.step(1e9)) {
  }
  Image image = job.take_image();
  make_opaque(image);
  return image;
}

RenderSettings thumbnail_settings(const Graph& graph, const NodeLibrary& library, int width, int height, int samples) {
  RenderSettings settings;
  settings.display = generate_shader(graph, library, {Target::Display, true});  // as thumbnail_shader bakes
  settings.width = width;
  settings.height = height;
  settings.samples = samples;
  settings.tile_size = 64;
  return settings;
}

}  // namespace fx::cli
