#include "fx/image_io.h"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cctype>
#include <fstream>
#include <stdexcept>
#include <utility>
#include <vector>

#include "fx/atomic_write.h"

namespace fx {
namespace {

std::string lowercase(std::string_view s) {
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(), [](unsigned char c) { return std::tolower(c); });
  return out;
}

struct FormatInfo {
  const char* oiio_name;  // the OpenImageIO plugin
  OIIO::TypeDesc pixel_type;
  int channels;  // alpha is always 1 in a render: RGB keeps files small, except EXR
};

FormatInfo format_info(ImageFormat format) {
  switch (format) {
    case ImageFormat::Png: return {"png", OIIO::TypeDesc::UINT8, 3};
    case ImageFormat::Png16: return {"png", OIIO::TypeDesc::UINT16, 3};
    case ImageFormat::Exr: return {"openexr", OIIO::TypeDesc::HALF, 4};
    case ImageFormat::Tiff: return {"tiff", OIIO::TypeDesc::UINT16, 3};
    case ImageFormat::Jpeg: return {"jpeg", OIIO::TypeDesc::UINT8, 3};
  }
  return {"png", OIIO::TypeDesc::UINT8, 3};
}

enum class CarrierKind { None, Png, Exr };

// What the first bytes say the file is, among the formats that carry a graph.
CarrierKind carrier_kind(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  unsigned char magic[8] = {0};
  if (!in.read(reinterpret_cast<char*>(magic), sizeof magic)) return CarrierKind::None;
  const unsigned char png[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  const unsigned char exr[4] = {0x76, 0x2f, 0x31, 0x01};
  if (std::equal(png, png + 8, magic)) return CarrierKind::Png;
  if (std::equal(exr, exr + 4, magic)) return CarrierKind::Exr;
  return CarrierKind::None;
}

// OpenEXR allocates an attribute's claimed size before it reads the value, so a few hundred
// bytes claiming a 1.2 GB attribute cost 1.2 GB (found by fuzz_image). A graph carrier comes from
// anyone: every attribute of its headers must fit in the file before OpenEXR sees it.
void check_exr_attribute_sizes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  const std::uintmax_t file_size = std::filesystem::file_size(path);
  auto refuse = [&](const std::string& why) {
    throw std::runtime_error(path.string() + ": cannot read image: OpenEXR header " + why);
  };
  auto printable = [](std::string text) {  // the message stays one line
    for (char& c : text) c = std::isprint(static_cast<unsigned char>(c)) ? c : '?';
    return text;
  };
  // A name or a type: at most 255 characters and a NUL (OpenEXR's own limit with long names).
  auto read_word = [&](std::string& word) {
    word.clear();
    for (char c; in.get(c);) {
      if (c == '\0') return;
      if (word.size() == 255) refuse("has a name longer than 255 characters");
      word += c;
    }
    refuse("is truncated");
  };
  char preamble[8];
  if (!in.read(preamble, sizeof preamble)) refuse("is truncated");
  const bool multipart = (static_cast<unsigned char>(preamble[5]) & 0x10) != 0;  // version flag bit 12
  std::string name, type;
  while (true) {
    read_word(name);
    if (name.empty()) return;  // the end of the header list (multi-part) or an empty header
    while (!name.empty()) {
      read_word(type);
      unsigned char size_bytes[4];
      if (!in.read(reinterpret_cast<char*>(size_bytes), 4)) refuse("is truncated");
      const std::uint32_t size =
          size_bytes[0] | size_bytes[1] << 8 | size_bytes[2] << 16 | static_cast<std::uint32_t>(size_bytes[3]) << 24;
      const std::uintmax_t left = file_size - static_cast<std::uintmax_t>(in.tellg());
      if (size > left)
        refuse("attribute '" + printable(name) + "' claims " + std::to_string(size) + " bytes; the file has " +
               std::to_string(left) + " left");
      in.seekg(size, std::ios::cur);
      read_word(name);
    }
    if (!multipart) return;
  }
}

}  // namespace

std::optional<ImageFormat> image_format_from_name(std::string_view name) {
  const std::string n = lowercase(name);
  if (n == "png") return ImageFormat::Png;
  if (n == "png16") return ImageFormat::Png16;
  if (n == "exr") return ImageFormat::Exr;
  if (n == "tif" || n == "tiff") return ImageFormat::Tiff;
  if (n == "jpg" || n == "jpeg") return ImageFormat::Jpeg;
  return std::nullopt;
}

std::optional<ImageFormat> image_format_from_path(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  if (ext.empty()) return std::nullopt;
  return image_format_from_name(std::string_view(ext).substr(1));
}

std::string_view image_format_name(ImageFormat format) {
  switch (format) {
    case ImageFormat::Png: return "png";
    case ImageFormat::Png16: return "png16";
    case ImageFormat::Exr: return "exr";
    case ImageFormat::Tiff: return "tif";
    case ImageFormat::Jpeg: return "jpg";
  }
  return "png";
}

bool format_carries_graph(ImageFormat format) {
  return format == ImageFormat::Png || format == ImageFormat::Png16 || format == ImageFormat::Exr;
}

namespace {

// OpenImageIO writes the file at `tmp` itself; messages name the file the user asked for.
// `pixels` are floats, `pixel_stride` bytes apart, of which the writer takes spec.nchannels.
void write_pixels_to(OIIO::ImageSpec spec, const float* pixels, OIIO::stride_t pixel_stride,
                     const std::filesystem::path& tmp, const std::filesystem::path& path, ImageFormat format,
                     const ImageMetadata& metadata) {
  auto fail = [&](const std::string& what) {
    throw std::runtime_error(path.string() + ": cannot write image: " + what);
  };
  const FormatInfo info = format_info(format);
  auto out = OIIO::ImageOutput::create(info.oiio_name);
  if (!out) fail("no OpenImageIO writer for " + std::string(info.oiio_name) + " (" + OIIO::geterror() + ")");
  if (format_carries_graph(format)) {
    if (!metadata.graph_json.empty()) spec.attribute(kGraphAttribute, metadata.graph_json);
    if (!metadata.generator.empty()) spec.attribute(kGeneratorAttribute, metadata.generator);
    if (metadata.frame >= 0) spec.attribute(kFrameAttribute, std::to_string(metadata.frame));
  }
  if (!metadata.generator.empty()) spec.attribute("Software", metadata.generator);
  if (format == ImageFormat::Jpeg) spec.attribute("Compression", "jpeg:95");
  if (format == ImageFormat::Exr) spec.attribute("compression", "zip");
  // Say what the values are rather than let readers guess from the format: `render` writes
  // EXR scene-linear (the accumulated mean) and the other formats display values (the graph's
  // exposure, tone map and gamma applied); the viewer's F12 EXR holds display values.
  spec.attribute("oiio:ColorSpace", metadata.linear ? "Linear" : "sRGB");
  spec.attribute(kValuesAttribute, metadata.linear ? "scene-linear" : "display");

  if (!out->open(tmp.string(), spec)) fail(out->geterror());
  if (!out->write_image(OIIO::TypeDesc::FLOAT, pixels, pixel_stride)) {
    const std::string error = out->geterror();
    out->close();
    fail(error);
  }
  if (!out->close()) fail(out->geterror());
}

void check_image(const Image& image, const std::filesystem::path& path) {
  if (image.width < 1 || image.height < 1 ||
      image.rgba.size() != static_cast<size_t>(image.width) * static_cast<size_t>(image.height) * 4) {
    throw std::invalid_argument(path.string() + ": cannot write an empty or malformed image");
  }
}

// The channels of `passes`, each with where it comes from: the beauty's channel c (0..3) or
// the AOV channel 4 + kAov*. One A: the coverage with the alpha pass, else the beauty's 1.
std::vector<std::pair<std::string, int>> pass_channels(PassSet passes) {
  std::vector<std::pair<std::string, int>> out;
  const bool alpha = (passes & pass_bit(RenderPass::Alpha)) != 0;
  for (const RenderPassInfo& p : render_passes()) {
    if ((passes & pass_bit(p.pass)) == 0 || (p.pass == RenderPass::Alpha && (passes & kBeautyOnly) != 0)) continue;
    for (size_t c = 0; c < p.channels.size(); ++c) {
      int source = 0;
      switch (p.pass) {
        case RenderPass::Beauty: source = c == 3 && alpha ? 4 + kAovCoverage : static_cast<int>(c); break;
        case RenderPass::Z: source = 4 + kAovDepth; break;
        case RenderPass::Normal: source = 4 + kAovNormal + static_cast<int>(c); break;
        case RenderPass::Albedo: source = 4 + kAovAlbedo + static_cast<int>(c); break;
        case RenderPass::Position: source = 4 + kAovPosition + static_cast<int>(c); break;
        case RenderPass::Steps: source = 4 + kAovSteps; break;
        case RenderPass::Alpha: source = 4 + kAovCoverage; break;
      }
      out.emplace_back(std::string(p.channels[c]), source);
    }
  }
  return out;
}

}  // namespace

void write_image(const Image& image, const std::filesystem::path& path, ImageFormat format,
                 const ImageMetadata& metadata) {
  check_image(image, path);
  const FormatInfo info = format_info(format);
  const OIIO::ImageSpec spec(image.width, image.height, info.channels, info.pixel_type);
  // The image is RGBA; a stride of 4 floats hands the writer only the channels it keeps.
  write_atomically(path, [&](const std::filesystem::path& tmp) {
    write_pixels_to(spec, image.rgba.data(), 4 * sizeof(float), tmp, path, format, metadata);
  });
}

void write_exr_passes(const Image& beauty, const AovImage& aovs, PassSet passes, const std::filesystem::path& path,
                      const ImageMetadata& metadata) {
  check_image(beauty, path);
  if (passes == 0) throw std::invalid_argument(path.string() + ": no passes to write");
  const auto channels = pass_channels(passes);
  const bool needs_aovs = std::any_of(channels.begin(), channels.end(), [](const auto& c) { return c.second >= 4; });
  if (needs_aovs && (aovs.width != beauty.width || aovs.height != beauty.height))
    throw std::invalid_argument(path.string() + ": the AOV passes were not rendered with the picture");
  OIIO::ImageSpec spec(beauty.width, beauty.height, static_cast<int>(channels.size()), OIIO::TypeDesc::FLOAT);
  spec.channelnames.clear();
  for (const auto& [name, source] : channels) {
    spec.channelnames.push_back(name);
    // Half floats keep colour well; depth and position need float32's range and precision.
    const int aov = source - 4;
    const bool half = aov < 0 || (aov >= kAovAlbedo && aov < kAovAlbedo + 3) || aov == kAovCoverage;
    spec.channelformats.push_back(half ? OIIO::TypeDesc::HALF : OIIO::TypeDesc::FLOAT);
    if (name == "A") spec.alpha_channel = static_cast<int>(spec.channelnames.size()) - 1;
    if (name == "Z") spec.z_channel = static_cast<int>(spec.channelnames.size()) - 1;
  }
  const size_t pixels = static_cast<size_t>(beauty.width) * static_cast<size_t>(beauty.height);
  std::vector<float> interleaved(pixels * channels.size());
  for (size_t i = 0; i < pixels; ++i)
    for (size_t c = 0; c < channels.size(); ++c) {
      const int source = channels[c].second;
      interleaved[i * channels.size() + c] = source < 4
                                                 ? beauty.rgba[i * 4 + static_cast<size_t>(source)]
                                                 : aovs.values[i * kAovChannels + static_cast<size_t>(source - 4)];
    }
  write_atomically(path, [&](const std::filesystem::path& tmp) {
    write_pixels_to(spec, interleaved.data(), OIIO::AutoStride, tmp, path, ImageFormat::Exr, metadata);
  });
}

ImageChannels read_image_channels(const std::filesystem::path& path) {
  auto in = OIIO::ImageInput::open(path.string());
  if (!in) throw std::runtime_error(path.string() + ": cannot read image: " + OIIO::geterror());
  const OIIO::ImageSpec& spec = in->spec();
  ImageChannels out;
  out.width = spec.width;
  out.height = spec.height;
  out.names = spec.channelnames;
  out.values.resize(static_cast<size_t>(spec.width) * static_cast<size_t>(spec.height) *
                    static_cast<size_t>(spec.nchannels));
  if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, out.values.data()))
    throw std::runtime_error(path.string() + ": cannot read image: " + in->geterror());
  in->close();
  return out;
}

Image read_image(const std::filesystem::path& path) {
  auto in = OIIO::ImageInput::open(path.string());
  if (!in) throw std::runtime_error(path.string() + ": cannot read image: " + OIIO::geterror());
  const OIIO::ImageSpec& spec = in->spec();
  Image image(spec.width, spec.height);
  const int channels = std::min(spec.nchannels, 4);
  std::fill(image.rgba.begin(), image.rgba.end(), 1.0f);
  if (!in->read_image(0, 0, 0, channels, OIIO::TypeDesc::FLOAT, image.rgba.data(), 4 * sizeof(float))) {
    throw std::runtime_error(path.string() + ": cannot read image: " + in->geterror());
  }
  if (channels == 1) {
    // Grey: copy into green and blue so comparisons see a colour image.
    for (size_t i = 0; i < image.rgba.size(); i += 4) image.rgba[i + 1] = image.rgba[i + 2] = image.rgba[i];
  }
  in->close();
  return image;
}

std::optional<std::string> read_image_attribute(const std::filesystem::path& path, std::string_view name) {
  if (carrier_kind(path) == CarrierKind::Exr) check_exr_attribute_sizes(path);
  auto in = OIIO::ImageInput::open(path.string());
  if (!in) throw std::runtime_error(path.string() + ": cannot read image: " + OIIO::geterror());
  const OIIO::ParamValue* value = in->spec().find_attribute(std::string(name), OIIO::TypeDesc::STRING);
  std::optional<std::string> result;
  if (value != nullptr) result = value->get_string_indexed(0);  // the whole string: get_string() formats for display
  in->close();
  return result;
}

std::optional<std::string> read_embedded_graph(const std::filesystem::path& path) {
  return read_image_attribute(path, kGraphAttribute);
}

bool looks_like_image_file(const std::filesystem::path& path) { return carrier_kind(path) != CarrierKind::None; }

}  // namespace fx
