#pragma once
// The one way fxplorer writes a user's file: into a temporary sibling, renamed over the target
// only when complete, so a failed or interrupted write never leaves a half-written file (and the
// temporary is removed on failure).
#include <filesystem>
#include <functional>
#include <string_view>

namespace fx {

// Calls `write(temporary)`, which writes the whole file at that path and throws on failure, then
// renames the temporary over `path`. On any failure the temporary is removed and the exception
// goes on (a failed rename throws std::runtime_error "PATH: cannot write: why").
void write_atomically(const std::filesystem::path& path,
                      const std::function<void(const std::filesystem::path& temporary)>& write);

// Writes bytes atomically. Throws std::runtime_error "PATH: cannot write: why".
void write_file_atomically(const std::filesystem::path& path, std::string_view bytes);

}  // namespace fx
