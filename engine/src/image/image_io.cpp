// SPDX-License-Identifier: MIT
#include "fx/image_io.h"

#include <OpenImageIO/imageio.h>
#include <sys/mman.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <utility>
#include <vector>

#include "fx/atomic_write.h"
#include "fx/graph_io.h"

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

// An image library's message as one line: OpenImageIO joins every error posted (the PNG writer
// posts one per failed buffer), and a message may end in a newline.
std::string first_line(const std::string& text) {
  const size_t start = text.find_first_not_of(" \t\r\n");
  if (start == std::string::npos) return "unknown error";
  std::string line = text.substr(start, text.find_first_of("\r\n", start) - start);
  while (!line.empty() && (line.back() == ' ' || line.back() == '\t')) line.pop_back();
  return line;
}

// An anonymous in-memory file (memfd) the image is encoded into, by its /proc path: the
// encoders then never meet a full disk. That matters because they do not all say so: libpng
// through OpenImageIO posts an error but write_image still returns true, and libjpeg's write
// error ends the process from inside the library (exit(1), its own line on stderr, the
// temporary left behind). OpenImageIO's in-memory IOProxy would do for PNG, JPEG and EXR, but
// its TIFF writer makes unreadable files through it (OIIO 2.4), while a memfd is a real file
// to every plugin. The bytes are then copied to the disk by fx::copy_fd_to_file, every write
// checked.
class EncodedImage {
 public:
  explicit EncodedImage(const std::filesystem::path& target) : fd_(::memfd_create("fxplorer-image", MFD_CLOEXEC)) {
    if (fd_ < 0) throw_write_error(target, std::string("cannot make an in-memory file: ") + std::strerror(errno));
  }
  EncodedImage(const EncodedImage&) = delete;
  EncodedImage& operator=(const EncodedImage&) = delete;
  ~EncodedImage() { ::close(fd_); }
  std::string path() const { return "/proc/self/fd/" + std::to_string(fd_); }
  int fd() const { return fd_; }

 private:
  int fd_;
};

// libpng's default error handler, which OpenImageIO's PNG reader keeps, prints "libpng error:
// ..." on stderr before OpenImageIO turns the error into its own message, which fxplorer already
// puts into its one line; so while an image is read, stderr goes into an in-memory file, and
// afterwards anything else that landed there (another thread's line) goes on to stderr. One
// thread at a time (the redirection is the process's); nested uses share the outer one.
class QuietImageLibraries {
 public:
  QuietImageLibraries() : lock_(mutex()) {
    if (depth()++ > 0) return;
    std::fflush(stderr);
    capture_ = ::memfd_create("fxplorer-stderr", MFD_CLOEXEC);
    if (capture_ < 0) return;  // nothing to redirect into: the library's line shows, nothing worse
    saved_ = ::dup(STDERR_FILENO);
    if (saved_ < 0 || ::dup2(capture_, STDERR_FILENO) < 0) {
      if (saved_ >= 0) ::close(saved_);
      ::close(capture_);
      saved_ = capture_ = -1;
    }
  }
  QuietImageLibraries(const QuietImageLibraries&) = delete;
  QuietImageLibraries& operator=(const QuietImageLibraries&) = delete;
  ~QuietImageLibraries() {
    if (--depth() > 0 || capture_ < 0) return;
    std::fflush(stderr);
    ::dup2(saved_, STDERR_FILENO);
    ::close(saved_);
    const std::string captured = read_whole_fd(capture_);
    ::close(capture_);
    for (size_t start = 0; start < captured.size();) {
      size_t end = captured.find('\n', start);
      end = end == std::string::npos ? captured.size() : end + 1;
      const std::string_view line(captured.data() + start, end - start);
      if (!line.starts_with("libpng ") && ::write(STDERR_FILENO, line.data(), line.size()) < 0) break;
      start = end;
    }
  }

 private:
  static std::recursive_mutex& mutex() {
    static std::recursive_mutex m;
    return m;
  }
  static int& depth() {  // guarded by mutex()
    static int d = 0;
    return d;
  }
  std::unique_lock<std::recursive_mutex> lock_;
  int capture_ = -1, saved_ = -1;
};

// The header of the file on disk read back: it opens as the format written, with the size and
// channels written (a file cut short or overwritten by something else does not).
void verify_written_header(const std::filesystem::path& tmp, const std::filesystem::path& path,
                           const OIIO::ImageSpec& written, const char* oiio_name) {
  const QuietImageLibraries quiet;
  auto in = OIIO::ImageInput::create(oiio_name);
  OIIO::ImageSpec spec;
  if (!in || !in->open(tmp.string(), spec))
    throw_write_error(path,
                      "the file written does not read back: " + first_line(in ? in->geterror() : OIIO::geterror()));
  in->close();
  if (spec.width != written.width || spec.height != written.height || spec.nchannels != written.nchannels)
    throw_write_error(
        path, "the file written reads back as " + std::to_string(spec.width) + "x" + std::to_string(spec.height) +
                  " with " + std::to_string(spec.nchannels) + " channels, not the " + std::to_string(written.width) +
                  "x" + std::to_string(written.height) + " with " + std::to_string(written.nchannels) + " written");
}

void check_embeddable(const std::filesystem::path& path, ImageFormat format, const ImageMetadata& metadata) {
  if (format_carries_graph(format) && metadata.graph_json.size() > kMaxGraphFileBytes)
    throw std::invalid_argument(path.string() + ": the graph is " + std::to_string(metadata.graph_json.size()) +
                                " bytes as compact JSON, more than the " +
                                std::to_string(kMaxGraphFileBytes / (1024 * 1024)) +
                                " MiB a graph file may be, so the image could not give it back: write a tif or jpg, "
                                "which carry no graph");
}

// Encodes the image (in memory, see EncodedImage), writes it atomically to `path` and verifies
// the file. `pixels` are floats, `pixel_stride` bytes apart, of which the writer takes
// spec.nchannels. Every message names `path`, the file the user asked for.
void write_pixels(OIIO::ImageSpec spec, const float* pixels, OIIO::stride_t pixel_stride,
                  const std::filesystem::path& path, ImageFormat format, const ImageMetadata& metadata) {
  check_embeddable(path, format, metadata);
  auto fail = [&](const std::string& what) {
    throw std::runtime_error(path.string() + ": cannot write image: " + first_line(what));
  };
  const FormatInfo info = format_info(format);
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

  EncodedImage encoded(path);
  {
    auto out = OIIO::ImageOutput::create(info.oiio_name);
    if (!out) fail("no OpenImageIO writer for " + std::string(info.oiio_name) + " (" + OIIO::geterror() + ")");
    if (!out->open(encoded.path(), spec)) fail(out->geterror());
    // Both the result and has_error(): some plugins post an error and still return true.
    const bool wrote = out->write_image(OIIO::TypeDesc::FLOAT, pixels, pixel_stride);
    if (!wrote || out->has_error()) {
      const std::string error = out->geterror();
      out->close();
      fail(error);
    }
    if (!out->close() || out->has_error()) fail(out->geterror());
  }
  write_atomically(
      path, [&](const std::filesystem::path& tmp) { copy_fd_to_file(encoded.fd(), tmp, path); },
      [&](const std::filesystem::path& tmp) { verify_written_header(tmp, path, spec, info.oiio_name); });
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
  write_pixels(spec, image.rgba.data(), 4 * sizeof(float), path, format, metadata);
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
  write_pixels(spec, interleaved.data(), OIIO::AutoStride, path, ImageFormat::Exr, metadata);
}

ImageChannels read_image_channels(const std::filesystem::path& path) {
  const QuietImageLibraries quiet;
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
  const QuietImageLibraries quiet;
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
  const QuietImageLibraries quiet;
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

std::optional<std::string> image_file_problem(const std::filesystem::path& path, int width, int height,
                                              std::optional<ImageFormat> format, const ImageMetadata* expected) {
  const QuietImageLibraries quiet;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return "it is not a file";
  if (std::filesystem::file_size(path, ec) == 0 || ec) return "it is empty";
  // An OpenEXR header's attribute sizes are checked before OpenEXR allocates them (fuzz_image).
  if (carrier_kind(path) == CarrierKind::Exr) {
    try {
      check_exr_attribute_sizes(path);
    } catch (const std::exception& e) {
      return std::string("it is corrupt (") + e.what() + ")";
    }
  }
  std::unique_ptr<OIIO::ImageInput> in;
  OIIO::ImageSpec spec;
  if (format) {
    in = OIIO::ImageInput::create(format_info(*format).oiio_name);
    if (!in || !in->open(path.string(), spec))
      return "it does not open as " + std::string(image_format_name(*format)) + " (" +
             first_line(in ? in->geterror() : OIIO::geterror()) + ")";
  } else {
    in = OIIO::ImageInput::open(path.string());
    if (!in) return "it does not open as an image (" + first_line(OIIO::geterror()) + ")";
    spec = in->spec();
  }
  if (spec.width != width || spec.height != height)
    return "it is " + std::to_string(spec.width) + "x" + std::to_string(spec.height) + ", not " +
           std::to_string(width) + "x" + std::to_string(height);
  if (format) {
    const FormatInfo info = format_info(*format);
    if (spec.nchannels != info.channels || spec.format != info.pixel_type)
      return "it has " + std::to_string(spec.nchannels) + " channels of " + spec.format.c_str() + ", not " +
             std::to_string(info.channels) + " of " + info.pixel_type.c_str();
  }
  if (expected != nullptr && format && format_carries_graph(*format)) {
    const OIIO::ParamValue* graph = spec.find_attribute(kGraphAttribute, OIIO::TypeDesc::STRING);
    if (graph == nullptr || graph->get_string_indexed(0) != expected->graph_json)
      return graph == nullptr ? "it carries no graph" : "it carries another graph";
    if (expected->frame >= 0) {
      const OIIO::ParamValue* frame = spec.find_attribute(kFrameAttribute, OIIO::TypeDesc::STRING);
      const std::string number = frame == nullptr ? "" : std::string(frame->get_string_indexed(0));
      if (number != std::to_string(expected->frame))
        return frame == nullptr ? "it carries no frame number"
                                : "it is frame " + number + ", not " + std::to_string(expected->frame);
    }
  }
  // Every pixel, a strip at a time (memory stays small whatever the size): a file cut short
  // anywhere fails here.
  const int strip = 64;
  std::vector<unsigned char> rows(spec.scanline_bytes() * static_cast<size_t>(strip));
  for (int y = spec.y; y < spec.y + spec.height; y += strip) {
    const int end = std::min(y + strip, spec.y + spec.height);
    if (!in->read_scanlines(0, 0, y, end, 0, 0, spec.nchannels, spec.format, rows.data()))
      return "it is truncated or corrupt (" + first_line(in->geterror()) + ")";
  }
  if (in->has_error()) return "it is truncated or corrupt (" + first_line(in->geterror()) + ")";
  in->close();
  return std::nullopt;
}

bool looks_like_image_file(const std::filesystem::path& path) { return carrier_kind(path) != CarrierKind::None; }

}  // namespace fx
