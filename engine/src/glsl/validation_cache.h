// SPDX-License-Identifier: MIT
#pragma once
// A record of the shaders glslang accepted, kept across processes: one empty file per shader,
// named by a 128-bit hash of what was validated. glslang sets up its built-in symbol tables in
// every process (~150 ms of CPU for #version 450 core, docs/PERFORMANCE.md "Start-up"), which is
// most of `fxplorer check`; a shader seen before skips it. Only successes are recorded, so an
// error is always glslang's own message. Best effort: a folder that cannot be written only
// means no record.
#include <filesystem>
#include <optional>
#include <string_view>

namespace fx::validation_cache {

// The record's file for `text` validated as `dialect_name`; nullopt when recording is off
// (FXPLORER_CACHE_DIR set to "", or neither it, XDG_CACHE_HOME nor HOME set).
std::optional<std::filesystem::path> entry_for(std::string_view dialect_name, std::string_view text);

bool known_valid(const std::filesystem::path& entry);
void remember_valid(const std::filesystem::path& entry);

}  // namespace fx::validation_cache
