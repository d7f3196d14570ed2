// SPDX-License-Identifier: MIT
// Frame sequences and video encoding for `render --frames` and `fxplorer video`.
#include "frame_sequence.h"

#include <spawn.h>
#include <sys/mman.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <regex>
#include <sstream>

#include "commands.h"
#include "fx/atomic_write.h"
#include "fx/graph_io.h"
#include "progress_line.h"

extern char** environ;

namespace fx::cli {

namespace {

constexpr long long kMaxFrame = 99'999'999;

long long parse_frame_number(const std::string& text, const std::string& spec) {
  if (text.empty() || text.size() > 9 || text.find_first_not_of("0123456789") != std::string::npos)
    bad_input("", "--frames " + spec + ": expected FIRST-LAST[:STEP] or one frame number, e.g. 0-239 or 0-239:2");
  const long long n = std::stoll(text);
  if (n > kMaxFrame) bad_input("", "--frames " + spec + ": frame numbers go up to " + std::to_string(kMaxFrame));
  return n;
}

// Where `pattern` holds its one %d / %0Nd field: {start, length}; {npos, 0} when none.
std::pair<size_t, size_t> pattern_field(const std::string& pattern) {
  static const std::regex field(R"(%(0\d{1,2})?d)");
  std::smatch m;
  if (!std::regex_search(pattern, m, field)) return {std::string::npos, 0};
  return {static_cast<size_t>(m.position(0)), static_cast<size_t>(m.length(0))};
}

std::string find_in_path(const std::string& program) {
  const char* path = std::getenv("PATH");
  std::string dirs = path ? path : "";
  size_t start = 0;
  while (start <= dirs.size()) {
    size_t end = dirs.find(':', start);
    if (end == std::string::npos) end = dirs.size();
    std::string dir = dirs.substr(start, end - start);
    if (!dir.empty()) {
      std::string candidate = dir + "/" + program;
      if (::access(candidate.c_str(), X_OK) == 0) return candidate;
    }
    start = end + 1;
  }
  return "";
}

std::string ffmpeg_missing(const std::string& output) {
  return "ffmpeg not found on PATH: install Debian's ffmpeg (apt-get install ffmpeg, or scripts/install-deps.sh) to "
         "encode " +
         output;
}

}  // namespace

std::vector<long long> parse_frame_list(const std::string& spec, int frame_count) {
  std::vector<long long> frames;
  if (spec.empty()) {
    for (long long f = 0; f < frame_count; ++f) frames.push_back(f);
    return frames;
  }
  std::string range = spec;
  long long step = 1;
  if (auto colon = spec.find(':'); colon != std::string::npos) {
    range = spec.substr(0, colon);
    step = parse_frame_number(spec.substr(colon + 1), spec);
    if (step < 1) bad_input("", "--frames " + spec + ": the step must be at least 1");
  }
  long long first = 0, last = 0;
  if (auto dash = range.find('-'); dash != std::string::npos) {
    first = parse_frame_number(range.substr(0, dash), spec);
    last = parse_frame_number(range.substr(dash + 1), spec);
  } else {
    first = last = parse_frame_number(range, spec);
  }
  if (last < first) bad_input("", "--frames " + spec + ": the last frame comes before the first");
  for (long long f = first; f <= last; f += step) frames.push_back(f);
  return frames;
}

std::pair<int, int> parse_shard(const std::string& spec) {
  static const std::regex pattern(R"(^(\d{1,6})/(\d{1,6})$)");
  std::smatch m;
  if (!std::regex_match(spec, m, pattern))
    bad_input("", "--shard " + spec + ": expected I/N, e.g. 0/4 (shard I of N, from 0)");
  const int index = std::stoi(m[1].str()), count = std::stoi(m[2].str());
  if (count < 1 || index >= count) bad_input("", "--shard " + spec + ": expected 0 <= I < N");
  return {index, count};
}

std::vector<long long> shard_of(const std::vector<long long>& frames, int index, int count) {
  std::vector<long long> out;
  for (size_t i = static_cast<size_t>(index); i < frames.size(); i += static_cast<size_t>(count))
    out.push_back(frames[i]);
  return out;
}

bool is_frame_pattern(const std::string& path) { return pattern_field(path).first != std::string::npos; }

std::string frame_file(const std::string& pattern, long long frame) {
  const auto [start, length] = pattern_field(pattern);
  if (start == std::string::npos) return pattern;
  const std::string rest = pattern.substr(0, start) + pattern.substr(start + length);
  if (rest.find('%') != std::string::npos || is_frame_pattern(pattern.substr(start + length)))
    bad_input(pattern, "an output pattern holds one %d or %04d field and no other %");
  char number[32];
  std::snprintf(number, sizeof number, pattern.substr(start, length).c_str(), static_cast<int>(frame));
  return pattern.substr(0, start) + number + pattern.substr(start + length);
}

AnimatedUniforms::AnimatedUniforms(const Graph& graph, const GeneratedShader& shader) {
  if (!graph.animation) return;
  for (const AnimationTrack& track : graph.animation->tracks) {
    const ParamSlot* slot = shader.find_param(track.node, track.param);
    if (!slot) continue;  // a pruned node: nothing draws it
    Slot s{slot->uniform, slot->type, track_segments(track), {}};
    if (s.segments.empty()) s.constant = evaluate_track(track, slot->type, 0.0);
    slots_.push_back(std::move(s));
  }
}

void AnimatedUniforms::apply(Renderer& renderer, double seconds) const {
  for_each(seconds, [&](const std::string& uniform, const std::vector<double>& v) { renderer.set_param(uniform, v); });
}

void AnimatedUniforms::for_each(double seconds,
                                const std::function<void(const std::string&, const std::vector<double>&)>& set) const {
  for (const Slot& s : slots_)
    set(s.uniform, s.segments.empty() ? s.constant : evaluate_segments(s.segments, s.type, seconds));
}

int render_sequence(Renderer& renderer, const Graph& graph, const GeneratedShader& shader, RenderSettings settings,
                    const SequenceOptions& o) {
  using Clock = std::chrono::steady_clock;
  const Animation animation = graph.animation.value_or(Animation{});
  const AnimatedUniforms uniforms(graph, shader);
  ImageMetadata metadata;
  metadata.graph_json = serialize_graph_compact(graph);  // every frame carries the whole graph
  metadata.generator = o.generator;
  metadata.linear = settings.linear;  // EXR frames hold the linear mean (cmd_render.cpp)
  const bool tty = !o.quiet && ::isatty(STDERR_FILENO);
  ProgressLine bar;
  const auto start = Clock::now();
  auto last_note = start;
  long long rendered = 0, skipped = 0, redrawn = 0;
  const long long total = static_cast<long long>(o.frames.size());
  for (long long frame : o.frames) {
    const std::string path = frame_file(o.pattern, frame);
    metadata.frame = frame;
    std::error_code ec;
    if (o.resume && std::filesystem::exists(path, ec)) {
      // A frame is complete only if it is this render's: it decodes to its last pixel, at this
      // size and format, carrying this graph and this frame number. Anything else (a file cut
      // short by a full disk or a copy, another render's frame, a stray file) is drawn again.
      const std::optional<std::string> problem =
          image_file_problem(path, settings.width, settings.height, o.format, &metadata);
      if (!problem) {
        ++skipped;
        continue;
      }
      ++redrawn;
      if (!o.quiet) {
        bar.finish();
        std::cerr << path << ": note: drawing the frame again: " << *problem << '\n';
      }
    }
    const double seconds = animation.frame_time(frame);
    uniforms.apply(renderer, seconds);
    settings.time = seconds;
    RenderJob job(renderer, settings);
    while (!job.step(0.25)) {
    }
    try {
      write_image(job.take_image(), path, o.format, metadata);
    } catch (...) {
      bar.finish();  // the one line of the failure starts a line of its own
      throw;
    }
    ++rendered;
    const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
    const double rate = rendered / std::max(elapsed, 1e-9);
    const long long done = rendered + skipped;
    char position[128];
    std::snprintf(position, sizeof position, "frame %lld (%lld/%lld), %.2f frames/s", frame, done, total, rate);
    if (tty) {
      bar.update(done, total, position, elapsed);
    } else if (!o.quiet && std::chrono::duration<double>(Clock::now() - last_note).count() >= 10.0) {
      // Logs (a Slurm job's output) get a line every 10 s instead of a redrawn bar.
      last_note = Clock::now();
      std::cerr << "fxplorer render: " << position << ", "
                << format_duration(static_cast<double>(total - done) / std::max(rate, 1e-9)) << " left\n";
    }
  }
  bar.finish();
  const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
  if (!o.quiet) {
    char line[240];
    const std::string over_bad = redrawn > 0 ? " (" + std::to_string(redrawn) + " over bad files)" : "";
    std::snprintf(line, sizeof line,
                  "fxplorer render: %lld frame(s) rendered%s, %lld already complete, in %s (%.2f frames/s)", rendered,
                  over_bad.c_str(), skipped, format_duration(elapsed).c_str(), rendered / std::max(elapsed, 1e-9));
    std::cerr << line << '\n';
  }
  if (!o.video.empty())
    encode_video(o.pattern, o.frames.empty() ? 0 : o.frames.front(), static_cast<long long>(o.frames.size()),
                 animation.fps, o.video, o.quiet);
  return kExitOk;
}

std::optional<SequenceOptions> plan_sequence(const Graph& graph, const std::string& output, const std::string& frames,
                                             const std::string& shard, bool resume, const std::string& video) {
  const bool pattern = is_frame_pattern(output);
  if (!pattern && frames.empty()) {
    if (!shard.empty()) bad_input("", "--shard splits a frame sequence: give -o with a %04d pattern or --frames");
    if (!video.empty()) bad_input("", "--video encodes a frame sequence: give -o with a %04d pattern");
    if (resume)
      bad_input(
          "",
          "--resume without a FILE skips complete frames of a sequence; one picture resumes from --resume CHECKPOINT");
    return std::nullopt;
  }
  if (output.empty()) bad_input("", "--frames renders files: give -o, e.g. -o frames/f_%04d.png");
  if (!pattern && frames.find_first_of("-:") != std::string::npos)
    bad_input(output, "--frames " + frames +
                          " renders several frames: the output needs a %04d pattern, e.g. frames/f_%04d.png");
  if (frames.empty() && !graph.animation)
    bad_input(output, "the graph has no animation: say which frames to render with --frames A-B");
  if (!video.empty() && !shard.empty())
    bad_input(
        "", "--video with --shard: each shard has only some frames; encode once every shard is done (fxplorer video)");
  if (!video.empty() && !pattern) bad_input("", "--video encodes a frame sequence: give -o with a %04d pattern");
  frame_file(output, 0);  // refuses patterns with other % fields before anything renders
  if (!video.empty() && find_in_path("ffmpeg").empty()) throw std::runtime_error(ffmpeg_missing(video));
  SequenceOptions o;
  o.pattern = output;
  o.frames = parse_frame_list(frames, graph.animation ? graph.animation->frame_count() : 1);
  if (!shard.empty()) {
    const auto [index, count] = parse_shard(shard);
    o.frames = shard_of(o.frames, index, count);
  }
  for (size_t i = 1; !video.empty() && i < o.frames.size(); ++i)
    if (o.frames[i] != o.frames[i - 1] + 1)
      bad_input("", "--video with --frames " + frames +
                        ": a video is made of consecutive frames; render them without a step (or encode such a "
                        "folder with fxplorer video)");
  o.resume = resume;
  o.video = video;
  return o;
}

int list_sequence_frames(const std::optional<SequenceOptions>& sequence) {
  if (!sequence) bad_input("", "--list-frames lists a frame sequence: give -o with a %04d pattern or --frames");
  for (long long f : sequence->frames) std::cout << f << '\n';
  return kExitOk;
}

void make_sequence_folder(const std::string& output) {
  const std::filesystem::path parent = std::filesystem::path(output).parent_path();
  std::error_code ec;
  if (is_frame_pattern(output) && !parent.empty()) std::filesystem::create_directories(parent, ec);
}

namespace {

// An anonymous in-memory file a child process writes into (its stderr, its -progress report).
class CapturedOutput {
 public:
  CapturedOutput() : fd_(::memfd_create("fxplorer-ffmpeg", 0)) {
    if (fd_ < 0) throw std::runtime_error(std::string("cannot capture ffmpeg's output: ") + std::strerror(errno));
  }
  CapturedOutput(const CapturedOutput&) = delete;
  CapturedOutput& operator=(const CapturedOutput&) = delete;
  ~CapturedOutput() { ::close(fd_); }
  int fd() const { return fd_; }
  std::string text() const { return read_whole_fd(fd_); }

 private:
  int fd_;
};

// ffmpeg's first message as one printable line, without its "[png @ 0x55d...] " context prefix.
std::string first_message(const std::string& text) {
  std::stringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    if (line.starts_with('[')) {
      if (auto close = line.find("] "); close != std::string::npos) line.erase(0, close + 2);
    }
    for (char& c : line) c = std::isprint(static_cast<unsigned char>(c)) ? c : ' ';
    if (line.find_first_not_of(' ') != std::string::npos) return line.substr(line.find_first_not_of(' '));
  }
  return "";
}

// The last "frame=N" of ffmpeg's -progress report: the frames it encoded.
long long frames_encoded(const std::string& progress) {
  long long frames = -1;
  std::stringstream lines(progress);
  for (std::string line; std::getline(lines, line);)
    if (line.starts_with("frame=")) frames = std::atoll(line.c_str() + 6);
  return frames;
}

}  // namespace

void encode_video(const std::string& pattern, long long first_frame, long long frame_count, double fps,
                  const std::string& output, bool quiet) {
  const std::string ffmpeg = find_in_path("ffmpeg");
  if (ffmpeg.empty()) throw std::runtime_error(ffmpeg_missing(output));
  namespace fs = std::filesystem;
  const fs::path out(output);
  const fs::path dir = out.parent_path().empty() ? fs::path(".") : out.parent_path();
  const std::string tmp = (dir / ("." + out.filename().string() + ".tmp" + std::to_string(::getpid()))).string();
  char rate[32];
  std::snprintf(rate, sizeof rate, "%.6g", fps);
  // ffmpeg's messages and its progress report go to in-memory files, not the terminal: with
  // -loglevel error it still exits 0 after a frame it could not decode (the video then lacks
  // it), so any message is a failure, told in one line, and the frames it encoded are counted.
  CapturedOutput messages, progress;
  constexpr int kProgressFd = 3;
  // yuv420p needs even sides: pad by one pixel rather than fail on an odd size. The muxer is
  // named because the temporary file's extension does not tell ffmpeg.
  std::string format = out.extension() == ".mkv" ? "matroska" : out.extension() == ".mov" ? "mov" : "mp4";
  std::vector<std::string> args{ffmpeg,
                                "-nostdin",
                                "-y",
                                "-loglevel",
                                "error",
                                "-nostats",
                                "-progress",
                                "pipe:" + std::to_string(kProgressFd),
                                "-framerate",
                                rate,
                                "-start_number",
                                std::to_string(first_frame),
                                "-i",
                                pattern,
                                "-c:v",
                                "libx264",
                                "-pix_fmt",
                                "yuv420p",
                                "-vf",
                                "pad=ceil(iw/2)*2:ceil(ih/2)*2",
                                "-r",
                                rate,
                                "-f",
                                format,
                                tmp};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, messages.fd(), STDERR_FILENO);
  posix_spawn_file_actions_adddup2(&actions, progress.fd(), kProgressFd);
  pid_t pid = 0;
  const int spawn_error = ::posix_spawn(&pid, ffmpeg.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawn_error != 0) throw std::runtime_error("cannot run " + ffmpeg + ": " + std::strerror(spawn_error));
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  std::error_code ec;
  const std::string message = first_message(messages.text());
  const long long encoded = frames_encoded(progress.text());
  std::string failure;
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || !message.empty())
    failure = message.empty()
                  ? "ffmpeg exited with status " + std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1)
                  : "ffmpeg: " + message;
  else if (encoded != frame_count)
    failure = "ffmpeg encoded " + std::to_string(std::max(encoded, 0LL)) + " of the " + std::to_string(frame_count) +
              " frames";
  if (!failure.empty()) {
    fs::remove(tmp, ec);
    throw std::runtime_error(output + ": cannot encode " + pattern + ": " + failure);
  }
  fs::rename(tmp, output, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw std::runtime_error(output + ": cannot write: " + ec.message());
  }
  if (!quiet) std::cerr << "fxplorer: wrote " << output << " (H.264, yuv420p, " << rate << " fps)\n";
}

}  // namespace fx::cli
