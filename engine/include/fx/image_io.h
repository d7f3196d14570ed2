// SPDX-License-Identifier: MIT
#pragma once
// Writing rendered images (OpenImageIO) and the graph they carry in their metadata, so that a
// render is a shareable graph: `fxplorer extract image.png` gets it back.
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include <vector>

#include "fx/image.h"
#include "fx/render_passes.h"

namespace fx {

enum class ImageFormat { Png, Png16, Exr, Tiff, Jpeg };

// The metadata keys (PNG: tEXt/iTXt chunks; EXR: string header attributes).
inline constexpr const char* kGraphAttribute = "fxplorer:graph";
inline constexpr const char* kGeneratorAttribute = "fxplorer:generator";
inline constexpr const char* kFrameAttribute = "fxplorer:frame";  // a sequence frame's number
// "scene-linear" or "display": what the pixel values are, in words a reader need not guess.
inline constexpr const char* kValuesAttribute = "fxplorer:values";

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
  // The pixels are scene-linear (RenderSettings::linear: before exposure, tone map and gamma)
  // rather than display values; the file's colour space and kValuesAttribute say which.
  bool linear = false;
};

// Writes atomically (fx/atomic_write.h): the image is encoded in memory, every byte written to
// a temporary file in the same folder is checked, the file is flushed to the disk, its size and
// its header read back are verified, and only then is it renamed over `path`; so a full disk,
// an encoder error or a short write leaves the old file whole and no temporary. An embedded
// graph is at most kMaxGraphFileBytes (what every reader accepts); a larger one is refused
// (std::invalid_argument) before anything is written. 8-bit formats get the values quantised with rounding; EXR
// keeps them as half floats (`render` hands it the linear mean, PNG/TIFF/JPEG display values). Throws
// std::runtime_error naming the path on failure.
void write_image(const Image& image, const std::filesystem::path& path, ImageFormat format,
                 const ImageMetadata& metadata = {});

// A multi-layer EXR of `passes` (`render --passes`), channels named as render_passes() says, in
// that order: the beauty (scene-linear) and albedo and alpha as half floats, Z, N, P and steps
// as float32. `aovs` (RenderJob::aovs()) is needed when passes holds more than the beauty.
// The graph and kValuesAttribute as write_image writes them; atomic the same way.
void write_exr_passes(const Image& beauty, const AovImage& aovs, PassSet passes, const std::filesystem::path& path,
                      const ImageMetadata& metadata = {});

// Every channel of an image, by name, as floats (a multi-layer EXR's passes).
struct ImageChannels {
  int width = 0, height = 0;
  std::vector<std::string> names;
  std::vector<float> values;  // names.size() per pixel, row-major, row 0 = the top
  // The index of a channel by name, -1 when the image has none of that name.
  int find(std::string_view name) const {
    for (size_t i = 0; i < names.size(); ++i)
      if (names[i] == name) return static_cast<int>(i);
    return -1;
  }
  float at(int x, int y, int channel) const {
    return values[(static_cast<size_t>(y) * static_cast<size_t>(width) + static_cast<size_t>(x)) * names.size() +
                  static_cast<size_t>(channel)];
  }
};
ImageChannels read_image_channels(const std::filesystem::path& path);

// Reads any image OpenImageIO understands into RGBA floats (alpha 1 where the file has none).
Image read_image(const std::filesystem::path& path);

// The graph JSON a render carries, nullopt when the image has none. Throws std::runtime_error
// when the file cannot be read as an image.
std::optional<std::string> read_embedded_graph(const std::filesystem::path& path);

// A string attribute of the image's header (kValuesAttribute, "oiio:ColorSpace", ...), nullopt
// when it has none. Throws std::runtime_error when the file cannot be read as an image.
std::optional<std::string> read_image_attribute(const std::filesystem::path& path, std::string_view name);

// What is wrong with an image file that should hold a `width`x`height` render in `format`
// (`render --resume` frames, `video` frames), nullopt when nothing: it must decode to its last
// pixel (a truncated file fails), and have that size and the format's channels and pixel type
// (nullopt `format`: any image OpenImageIO reads, any channels). With `expected`, a
// graph-carrying format must also carry exactly its graph_json and its frame (when >= 0). The
// reason is a few words, without the path ("it is truncated or corrupt (...)").
std::optional<std::string> image_file_problem(const std::filesystem::path& path, int width, int height,
                                              std::optional<ImageFormat> format,
                                              const ImageMetadata* expected = nullptr);

// Whether the file starts like a PNG or an OpenEXR image (so `render` takes it as a graph
// carrier rather than as JSON).
bool looks_like_image_file(const std::filesystem::path& path);

}  // namespace fx
