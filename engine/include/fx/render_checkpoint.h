// SPDX-License-Identifier: MIT
#pragma once
// A long render's finished work on disk, so a render killed by a crash, a driver reset or a
// reboot continues where it stopped (`fxplorer render --checkpoint FILE` / `--resume FILE`).
// Finished tiles are kept as the float pixels the render produced (every sample of a tile is
// drawn before it is resolved, so a finished tile needs no accumulation sums), with the tiles
// still to draw and a key of everything that decides the pixels (shader source, param values,
// size, samples, time): a checkpoint is only resumed by the render it came from.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "fx/image.h"

namespace fx {

struct RenderCheckpoint {
  std::uint64_t key = 0;
  struct Rect {
    int x = 0, y = 0, width = 0, height = 0;  // GL coordinates (origin bottom left) of the picture
  };
  std::vector<Rect> pending;  // tiles not finished yet, in drawing order
  Image image;                // the picture so far (unfinished tiles are black)
};

// A binary file: "fxplorer-checkpoint 1\n", then the key, the size, the pending rectangles and
// the float RGBA pixels, little-endian.
std::string encode_checkpoint(const RenderCheckpoint& checkpoint);
// Throws std::invalid_argument (a one-line reason) for anything that is not a whole checkpoint:
// a length other than its header claims (checked before anything is allocated), a tile outside
// the image, a pixel value that is not finite.
RenderCheckpoint decode_checkpoint(std::string_view bytes);

// The fixed part of a checkpoint: the magic line, the key, the size and the tile count.
inline constexpr std::size_t kCheckpointHeaderBytes = 22 + 8 + 4 + 4 + 8;
// The whole file's length as its first kCheckpointHeaderBytes claim it (so a reader can compare
// it with the file's size before reading the rest). Throws std::invalid_argument for a header
// that is not a checkpoint's, out of range or cut short.
std::uint64_t checkpoint_file_size(std::string_view header);

}  // namespace fx
