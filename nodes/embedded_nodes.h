// SPDX-License-Identifier: MIT
#pragma once
// The node library files compiled into the binary (see cmake/embed_nodes.cmake).
#include <span>
#include <string_view>

namespace fx {

struct EmbeddedFile {
  std::string_view path;     // relative to nodes/, e.g. "fractal/mandelbulb.glsl"
  std::string_view content;
};

std::span<const EmbeddedFile> embedded_node_files();

}  // namespace fx
