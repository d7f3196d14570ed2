#include "fx/render_checkpoint.h"

#include <bit>
#include <cstring>
#include <stdexcept>

#include "fx/renderer.h"

namespace fx {
namespace {

constexpr std::string_view kMagic = "fxplorer-checkpoint 1\n";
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

RenderCheckpoint decode_checkpoint(std::string_view bytes) {
  if (!bytes.starts_with(kMagic)) throw std::invalid_argument("not an fxplorer render checkpoint");
  Reader in(bytes.substr(kMagic.size()));
  RenderCheckpoint c;
  c.key = in.get<std::uint64_t>();
  const std::int32_t width = in.get<std::int32_t>(), height = in.get<std::int32_t>();
  if (width < 1 || height < 1 || static_cast<long long>(width) * height > kMaxImagePixels) {
    throw std::invalid_argument("the checkpoint's image size " + std::to_string(width) + "x" + std::to_string(height) +
                                " is out of range");
  }
  const std::uint64_t count = in.get<std::uint64_t>();
  if (count > static_cast<std::uint64_t>(width) * static_cast<std::uint64_t>(height)) {
    throw std::invalid_argument("the checkpoint lists more tiles than its image has pixels");
  }
  in.need(count * 16);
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
  c.image = Image(width, height);
  const size_t floats = c.image.rgba.size();
  std::memcpy(c.image.rgba.data(), in.take(floats * sizeof(float)), floats * sizeof(float));
  if (!in.at_end()) throw std::invalid_argument("the checkpoint has trailing bytes");
  return c;
}

}  // namespace fx
