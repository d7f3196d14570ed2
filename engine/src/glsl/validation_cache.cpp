// SPDX-License-Identifier: MIT
#include "validation_cache.h"

#include <fcntl.h>
#include <glslang/build_info.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace fx::validation_cache {
namespace {

// Bump when validate_glsl changes what it accepts (messages, resource limits, the wrapper).
constexpr std::string_view kRecordVersion = "fxplorer-valid-glsl 2";

std::uint64_t fnv1a(std::string_view text, std::uint64_t hash) {
  for (unsigned char c : text) hash = (hash ^ c) * 0x100000001b3ull;
  return hash;
}

std::optional<std::filesystem::path> folder() {
  if (const char* dir = std::getenv("FXPLORER_CACHE_DIR")) {
    if (*dir == '\0') return std::nullopt;
    return std::filesystem::path(dir);
  }
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg) return std::filesystem::path(xdg) / "fxplorer";
  if (const char* home = std::getenv("HOME"); home && *home) return std::filesystem::path(home) / ".cache" / "fxplorer";
  return std::nullopt;
}

}  // namespace

std::optional<std::filesystem::path> entry_for(std::string_view dialect_name, std::string_view text) {
  std::optional<std::filesystem::path> dir = folder();
  if (!dir) return std::nullopt;
  std::string key(kRecordVersion);
  key += " glslang " + std::to_string(GLSLANG_VERSION_MAJOR) + "." + std::to_string(GLSLANG_VERSION_MINOR) + "." +
         std::to_string(GLSLANG_VERSION_PATCH) + GLSLANG_VERSION_FLAVOR + " ";
  key += dialect_name;
  key += '\n';
  key += text;
  // Two FNV-1a hashes from different offsets: 128 bits, so a broken shader never passes for a
  // recorded one by chance.
  char name[33];
  std::snprintf(name, sizeof name, "%016llx%016llx", static_cast<unsigned long long>(fnv1a(key, 0xcbf29ce484222325ull)),
                static_cast<unsigned long long>(fnv1a(key, 0x84222325cbf29ce4ull)));
  return *dir / "valid-glsl" / name;
}

bool known_valid(const std::filesystem::path& entry) { return ::access(entry.c_str(), F_OK) == 0; }

void remember_valid(const std::filesystem::path& entry) {
  std::error_code ec;
  std::filesystem::create_directories(entry.parent_path(), ec);
  // An empty file is whole the moment it exists: concurrent writers cannot leave half a record.
  if (int fd = ::open(entry.c_str(), O_WRONLY | O_CREAT | O_CLOEXEC, 0644); fd >= 0) ::close(fd);
}

}  // namespace fx::validation_cache
