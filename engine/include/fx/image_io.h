#pragma once
// Writing rendered images (OpenImageIO) and the graph they carry in their metadata, so that a
// render is a shareable graph: `fxplorer extract image.png` gets it back.
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "fx/image.h"

namespace fx {

enum class ImageFormat { Png, Png16, Exr, Tiff, Jpeg };

// The metadata keys (PNG: tEXt/iTXt chunks; EXR: string header attributes).
inline constexpr const char* kGraphAttribute = "fxplorer:graph";
inline constexpr const char* kGeneratorAttribute = "fxplorer:generator";
inline constexpr const char* kFrameAttribute = "fxplorer:frame";  // a sequence frame's number

// "png", "png16", "exr", "tif"/"tiff", "jpg"/"jpeg"; nullopt for anything else.
std::optional<ImageFormat> image_format_from_name(std::string_view name);
// From the file extension (.png is 8-bit); nullopt when the extension names no format.
std::optional<ImageFormat> image_format_from_path(const std::filesystem::path& path);
std::string_view image_format_name(ImageFormat format);
// Whether the format keeps the graph (PNG, EXR); TIFF and JPEG do not.
bool format_carries_graph(ImageFormat format);

struct ImageMetadata {
  std::string graph_json;  // written under kGraphAttribute when not empty
  std::string generator;   // written under kGeneratorAttribute when not empty
  long long frame = -1;    // written under kFrameAttribute when >= 0 (render --frames)
};

// Writes atomically: a temporary file in the same folder, renamed over `path` at the end, so
// an error leaves no partial file. 8-bit formats get the display values quantised with rounding;
// EXR keeps them as half floats. Throws std::runtime_error naming the path on failure.
void write_image(const Image& image, const std::filesystem::path& path, ImageFormat format,
                 const ImageMetadata& metadata = {});

// Reads any image OpenImageIO understands into RGBA floats (alpha 1 where the file has none).
Image read_image(const std::filesystem::path& path);

// The graph JSON a render carries, nullopt when the image has none. Throws std::runtime_error
// when the file cannot be read as an image.
std::optional<std::string> read_embedded_graph(const std::filesystem::path& path);

// Whether the file starts like a PNG or an OpenEXR image (so `render` takes it as a graph
// carrier rather than as JSON).
bool looks_like_image_file(const std::filesystem::path& path);

}  // namespace fx
