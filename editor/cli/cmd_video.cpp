// SPDX-License-Identifier: MIT
// fxplorer video: a folder of numbered frames (render --frames) -> one H.264 video through ffmpeg.
#include <algorithm>
#include <filesystem>
#include <map>
#include <regex>

#include "commands.h"
#include "frame_sequence.h"
#include "fx/graph_io.h"
#include "fx/image.h"
#include "fx/image_io.h"

namespace fx::cli {
namespace {

struct VideoOptions {
  std::string folder;
  std::string output;
  double fps = 0.0;  // 0: the graph's, from the first frame
  bool quiet = false;
};

struct Sequence {
  std::string prefix, suffix;
  size_t digits = 0;  // zero-padded width, 0 when not padded
  std::vector<long long> frames;
};

// The one numbered sequence in the folder: names PREFIX<digits>.png, all with the same prefix.
Sequence find_sequence(const std::string& folder) {
  static const std::regex name(R"(^(.*?)(\d+)(\.png)$)");
  std::map<std::string, Sequence> found;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(folder, ec)) {
    const std::string file = entry.path().filename().string();
    std::smatch m;
    if (!entry.is_regular_file() || file.starts_with(".") || !std::regex_match(file, m, name)) continue;
    Sequence& s = found[m[1].str()];
    s.prefix = m[1].str();
    s.suffix = m[3].str();
    const std::string digits = m[2].str();
    if (digits.size() > 1 && digits[0] == '0') s.digits = digits.size();
    s.frames.push_back(std::stoll(digits));
  }
  if (ec) bad_input(folder, "cannot list the folder: " + ec.message());
  if (found.empty()) bad_input(folder, "no numbered PNG frames (NAME0000.png) in the folder");
  if (found.size() > 1) {
    std::string prefixes;
    for (const auto& [prefix, _] : found) prefixes += (prefixes.empty() ? "'" : ", '") + prefix + "'";
    bad_input(folder, "several frame sequences (" + prefixes + "); put each in its own folder");
  }
  Sequence s = found.begin()->second;
  std::sort(s.frames.begin(), s.frames.end());
  for (size_t i = 1; i < s.frames.size(); ++i)
    if (s.frames[i] != s.frames[i - 1] + 1)
      bad_input(folder, "frame " + std::to_string(s.frames[i - 1] + 1) + " is missing (frames " +
                            std::to_string(s.frames.front()) + " to " + std::to_string(s.frames.back()) +
                            " must all be there); render it with --resume");
  return s;
}

// Every frame decodes to its last pixel at the first frame's size, so a frame cut short (a full
// disk, a killed copy) stops the encode with its name instead of a video that lacks it.
void check_frames(const std::string& pattern, const std::vector<long long>& frames) {
  const std::string first = frame_file(pattern, frames.front());
  Image image;
  try {
    image = read_image(first);
  } catch (const std::exception& e) {
    std::string message = e.what();
    if (message.starts_with(first + ": ")) message.erase(0, first.size() + 2);
    throw std::runtime_error(first + ": a bad frame: " + message +
                             "; render it again (render --resume redraws bad frames)");
  }
  for (long long frame : frames) {
    const std::string file = frame_file(pattern, frame);
    if (auto problem = image_file_problem(file, image.width, image.height, std::nullopt))
      throw std::runtime_error(file + ": a bad frame: " + *problem +
                               "; render it again (render --resume redraws bad frames)");
  }
}

int video_command(const VideoOptions& o) {
  if (o.output.empty()) bad_input("", "video needs -o OUT.mp4");
  std::error_code ec;
  if (!std::filesystem::is_directory(o.folder, ec)) bad_input(o.folder, "not a folder of frames");
  if (o.fps < 0.0 || o.fps > 1000.0) bad_input("", "--fps: expected frames per second, 0 < fps <= 1000");
  check_output_writable(o.output);
  const Sequence s = find_sequence(o.folder);
  const std::string field = s.digits > 0 ? "%0" + std::to_string(s.digits) + "d" : "%d";
  const std::string pattern = (std::filesystem::path(o.folder) / (s.prefix + field + s.suffix)).string();
  double fps = o.fps;
  if (fps == 0.0) {
    // The frames carry their graph: its animation says the rate it was made for.
    fps = Animation{}.fps;
    try {
      const std::string first = frame_file(pattern, s.frames.front());
      if (auto graph = read_embedded_graph(first)) {
        const Graph g = parse_graph_fragment(*graph, first);
        if (g.animation) fps = g.animation->fps;
      }
    } catch (const std::exception&) {
      // A frame without a readable graph gets the default rate; ffmpeg reports unreadable frames.
    }
  }
  check_frames(pattern, s.frames);
  encode_video(pattern, s.frames.front(), static_cast<long long>(s.frames.size()), fps, o.output, o.quiet);
  return kExitOk;
}

}  // namespace

void register_video(CLI::App& app, const GlobalOptions&, CommandBody& run) {
  auto options = std::make_shared<VideoOptions>();
  CLI::App* cmd = app.add_subcommand("video", kVideoAbout);
  cmd->add_option("folder", options->folder, "Folder of numbered PNG frames (render -o DIR/f_%04d.png --frames ...)")
      ->required()
      ->type_name("DIR");
  cmd->add_option("-o,--output", options->output, "Video to write (.mp4, .mkv, .mov)")->type_name("OUT.mp4");
  cmd->add_option("--fps", options->fps, "Frames per second (default: the animation's, from the frames' graph)");
  cmd->add_flag("-q,--quiet", options->quiet, "No notes");
  cmd->callback([&run, options] { run = [options] { return video_command(*options); }; });
}

}  // namespace fx::cli
