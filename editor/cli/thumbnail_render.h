// SPDX-License-Identifier: MIT
#pragma once
// Rendering and caching library thumbnails (model/library_index.h keys and lists them), shared by
// `fxplorer thumbnails` and the viewer's Library panel, both in fxplorer-gl.
#include <filesystem>
#include <optional>
#include <string>

#include "fx/codegen.h"
#include "fx/image.h"
#include "fx/renderer.h"

namespace fx::cli {

inline constexpr int kThumbnailSamples = 8;  // default jittered samples of a thumbnail

// The cached thumbnail at `path` when it is a readable PNG of width x height; none otherwise (a
// missing, truncated, corrupt, oversized or other-sized file: the caller renders it again).
std::optional<Image> read_cached_thumbnail(const std::filesystem::path& path, int width, int height);
// Writes the thumbnail atomically (the folder made first), carrying the graph it shows.
void write_thumbnail(const Image& image, const std::filesystem::path& path, const std::string& graph_json);
// A thumbnail's program: every param baked (a thumbnail never changes one).
GeneratedShader thumbnail_shader(const Graph& graph, const NodeLibrary& library);
// Its settings: the size, the samples, small tiles, and the graph's display program to resolve
// them (RenderSettings::display).
RenderSettings thumbnail_settings(const Graph& graph, const NodeLibrary& library, int width, int height, int samples);
// A thumbnail is opaque: the alpha the render leaves (coverage) would show the file manager's or
// the panel's background through the sky.
void make_opaque(Image& image);
// The thumbnail of `graph` drawn whole with the program `renderer` holds (thumbnail_shader),
// opaque: the command line's thumbnails (the Library panel steps its job between frames).
Image render_thumbnail(Renderer& renderer, const Graph& graph, const NodeLibrary& library, int width, int height,
                       int samples);

}  // namespace fx::cli
