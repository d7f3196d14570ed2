// SPDX-License-Identifier: MIT
#include "fx/render_checkpoint.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "fx/renderer.h"

namespace fx {
namespace {

constexpr std::string_view kMagic = "fxplorer-checkpoint 1\n";
static_assert(kCheckpointHeaderBytes == kMagic.size() + 8 + 4 + 4 + 8, "magic, key, width, height, tile count");
constexpr std::uint64_t kTileBytes = 4 * sizeof(std::int32_t);
constexpr std::uint64_t kPixelBytes = 4 * sizeof(float);
static_assert(std::endian::native == std::endian::little, "checkpoints are written little-endian as in memory");

template <typename T>
void put(std::string& out, T value) {
  out.append(reinterpret_cast<const char*>(&value), sizeof value);
}

class Reader {
 public:
  explicit Reader(std::string_view bytes) : bytes_(bytes) {}
  template <typename T>
  T get() {
    T value{};
    need(sizeof value);
    std::memcpy(&value, bytes_.data() + at_, sizeof value);
    at_ += sizeof value;
    return value;
  }
  void need(size_t n) const {
    if (bytes_.size() - at_ < n) throw std::invalid_argument("the checkpoint is truncated");
  }
  const char* take(size_t n) {
    need(n);
    const char* p = bytes_.data() + at_;
    at_ += n;
    return p;
  }
  bool at_end() const { return at_ == bytes_.size(); }

 private:
  std::string_view bytes_;
  size_t at_ = 0;
};

}  // namespace

std::string encode_checkpoint(const RenderCheckpoint& c) {
  std::string out(kMagic);
  put(out, c.key);
  put(out, static_cast<std::int32_t>(c.image.width));
  put(out, static_cast<std::int32_t>(c.image.height));
  put(out, static_cast<std::uint64_t>(c.pending.size()));
  for (const RenderCheckpoint::Rect& r : c.pending) {
    for (int v : {r.x, r.y, r.width, r.height}) put(out, static_cast<std::int32_t>(v));
  }
  out.append(reinterpret_cast<const char*>(c.image.rgba.data()), c.image.rgba.size() * sizeof(float));
  return out;
}

std::uint64_t checkpoint_file_size(std::string_view header) {
  if (!header.starts_with(kMagic)) throw std::invalid_argument("not an fxplorer render checkpoint");
  if (header.size() < kCheckpointHeaderBytes) throw std::invalid_argument("the checkpoint is truncated");
  Reader in(header.substr(kMagic.size()));
  (void)in.get<std::uint64_t>();  // the key
  const std::int32_t width = in.get<std::int32_t>(), height = in.get<std::int32_t>();
  if (width < 1 || height < 1 || static_cast<long long>(width) * height > kMaxImagePixels) {
    throw std::invalid_argument("the checkpoint's image size " + std::to_string(width) + "x" + std::to_string(height) +
                                " is out of range");
  }
  const std::uint64_t pixels = static_cast<std::uint64_t>(width) * static_cast<std::uint64_t>(height);
  const std::uint64_t count = in.get<std::uint64_t>();
  if (count > pixels) throw std::invalid_argument("the checkpoint lists more tiles than its image has pixels");
  return kCheckpointHeaderBytes + count * kTileBytes + pixels * kPixelBytes;
}

RenderCheckpoint decode_checkpoint(std::string_view bytes) {
  // The length the header claims is checked before anything is allocated: a few bytes claiming
  // a 16384x16384 picture are refused rather than cost 4 GiB.
  const std::uint64_t expected = checkpoint_file_size(bytes.substr(0, std::min(bytes.size(), kCheckpointHeaderBytes)));
  if (bytes.size() != expected)
    throw std::invalid_argument(
        std::string(bytes.size() < expected ? "the checkpoint is truncated" : "the checkpoint has trailing bytes") +
        ": its header claims " + std::to_string(expected) + " bytes, the file has " + std::to_string(bytes.size()));
  Reader in(bytes.substr(kMagic.size()));
  RenderCheckpoint c;
  c.key = in.get<std::uint64_t>();
  const std::int32_t width = in.get<std::int32_t>(), height = in.get<std::int32_t>();
  const std::uint64_t count = in.get<std::uint64_t>();
  for (std::uint64_t i = 0; i < count; ++i) {
    RenderCheckpoint::Rect r;
    r.x = in.get<std::int32_t>();
    r.y = in.get<std::int32_t>();
    r.width = in.get<std::int32_t>();
    r.height = in.get<std::int32_t>();
    if (r.width < 1 || r.height < 1 || r.x < 0 || r.y < 0 || r.x > width - r.width || r.y > height - r.height) {
      throw std::invalid_argument("the checkpoint has a tile outside its image");
    }
    c.pending.push_back(r);
  }
  // Every value finite before the picture is made: a NaN would spread through the finished
  // tiles and into the written image.
  const size_t floats = static_cast<size_t>(width) * static_cast<size_t>(height) * 4;
  const char* pixels = in.take(floats * sizeof(float));
  for (size_t i = 0; i < floats; ++i) {
    float v = 0.0f;
    std::memcpy(&v, pixels + i * sizeof(float), sizeof v);
    if (!std::isfinite(v))
      throw std::invalid_argument("the checkpoint's pixel " + std::to_string(i / 4 % static_cast<size_t>(width)) + "," +
                                  std::to_string(i / 4 / static_cast<size_t>(width)) + " is not a finite number");
  }
  c.image = Image(width, height);
  std::memcpy(c.image.rgba.data(), pixels, floats * sizeof(float));
  return c;
}

}  // namespace fx
