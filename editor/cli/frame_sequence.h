// SPDX-License-Identifier: MIT
#pragma once
// Frame sequences for `render` (docs/animation.md): which frames (--frames, --shard), where
// (a printf-style %0Nd pattern), skipping complete ones (--resume), one GL context and one
// program for the whole range, animated uniforms set per frame, and the video encoder.
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "fx/codegen.h"
#include "fx/graph.h"
#include "fx/image_io.h"
#include "fx/renderer.h"

namespace fx::cli {

// "0-239", "0-239:2", "12"; "" = every frame of the animation (frame_count frames).
// Bad input (exit 2) for anything else, naming --frames.
std::vector<long long> parse_frame_list(const std::string& spec, int frame_count);
// "I/N" -> {I, N} with 0 <= I < N.
std::pair<int, int> parse_shard(const std::string& spec);
// Every N-th frame of the list starting at position I: the shards of one list are disjoint
// and together cover it.
std::vector<long long> shard_of(const std::vector<long long>& frames, int index, int count);

// Whether an output path names a sequence: it holds one %d or %0Nd.
bool is_frame_pattern(const std::string& path);
// The pattern with the frame number in it. Bad input when the pattern holds other % fields.
std::string frame_file(const std::string& pattern, long long frame);

// The animated params' uniforms of `shader` at `seconds`, set on the renderer. Tracks are
// turned into segment tables once, so per frame this is a lookup and a cubic per component.
class AnimatedUniforms {
 public:
  AnimatedUniforms(const Graph& graph, const GeneratedShader& shader);
  void apply(Renderer& renderer, double seconds) const;
  // Each animated uniform and its value at `seconds` (the viewer also sets its distance probe).
  void for_each(double seconds,
                const std::function<void(const std::string& uniform, const std::vector<double>& value)>& set) const;

 private:
  struct Slot {
    std::string uniform;
    ParamType type;
    std::vector<TrackSegment> segments;
    std::vector<double> constant;  // a one-key track
  };
  std::vector<Slot> slots_;
};

struct SequenceOptions {
  std::string pattern;            // output path with %0Nd
  std::vector<long long> frames;  // already sharded
  bool resume = false;            // skip frames whose files are complete (image_file_problem finds none)
  bool quiet = false;
  ImageFormat format = ImageFormat::Png;
  std::string generator;  // image metadata
  std::string video;      // encode the frames into this file afterwards ("" = no)
};

// Renders every frame of the list with one renderer (its shader already set). Returns the exit code.
int render_sequence(Renderer& renderer, const Graph& graph, const GeneratedShader& shader, RenderSettings settings,
                    const SequenceOptions& options);

// ffmpeg -framerate FPS -i PATTERN -c:v libx264 -pix_fmt yuv420p OUT, written atomically.
// Throws std::runtime_error (exit 1, one line) when ffmpeg is missing, fails, prints any error
// (a frame it cannot decode) or encodes other than `frame_count` frames.
void encode_video(const std::string& pattern, long long first_frame, long long frame_count, double fps,
                  const std::string& output, bool quiet);

}  // namespace fx::cli

namespace fx::cli {

// The sequence `render` was asked for, nullopt for one picture: an output pattern or --frames
// make a sequence (all frames of the animation when --frames is left out); --shard, --video
// and --resume without a FILE need one. Bad input (exit 2) otherwise.
std::optional<SequenceOptions> plan_sequence(const Graph& graph, const std::string& output, const std::string& frames,
                                             const std::string& shard, bool resume, const std::string& video);
// render --list-frames: the frame numbers, one a line, on stdout.
int list_sequence_frames(const std::optional<SequenceOptions>& sequence);
// Makes the folder of a frame pattern's files, so `-o frames/f_%04d.png` needs no mkdir.
void make_sequence_folder(const std::string& output);

}  // namespace fx::cli
