// SPDX-License-Identifier: MIT
// fxplorer render: a graph (or an image carrying one) -> an image file, headless through EGL.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <optional>
#include <regex>
#include <sstream>

#include "commands.h"
#include "frame_sequence.h"
#include "fx/bound_probe.h"
#include "fx/codegen.h"
#include "fx/gl_context.h"
#include "fx/graph_io.h"
#include "fx/image_io.h"
#include "fx/render_checkpoint.h"
#include "fx/render_passes.h"
#include "fx/render_stats.h"
#include "fx/renderer.h"
#include "progress_line.h"

namespace fx::cli {
namespace {

// Each side of a picture at most this: with tiles the GPU's limit does not matter, but a side
// this long already means gigabytes of pixels.
constexpr int kMaxImageSide = 65536;
constexpr int kMaxSamples = 1 << 16;

struct RenderOptions {
  std::string input;
  std::string output;
  std::string size = "1280x720";
  int samples = 16;
  double noise = 0.0;             // adaptive sampling: stop a tile below this noise (0 = off)
  int min_samples = 8;            // ... but not before this many samples
  std::string passes = "beauty";  // --passes, fx/render_passes.h
  int tile = kDefaultTileSize;
  double time = 0.0;
  std::string camera;
  std::string format;
  bool quiet = false;
  bool uniforms = false;  // keep params as uniforms instead of baking them
  int bench = 0;
  bool list_gpus = false;
  bool no_cone = false;   // march every camera ray from the camera (no cone pre-pass)
  bool no_probe = false;  // --no-probe-bound: no probed bound where the nodes declare none
  double draw_budget = kDefaultDrawBudget;
  bool draw_stats = false;
  std::string checkpoint;
  double checkpoint_every = 60.0;
  std::string resume;
  int stop_after_tiles = 0;          // test flag: write the checkpoint and stop, as a crash would
  std::string frames, shard, video;  // a frame sequence (frame_sequence.h)
  bool resume_frames = false;        // --resume without a FILE: skip the complete frames
  bool list_frames = false;          // print the sequence's frame numbers and stop (scripts/slurm-render.sh)
};

std::pair<int, int> parse_size(const std::string& text) {
  static const std::regex pattern(R"(^\s*(\d{1,9})\s*[xX]\s*(\d{1,9})\s*$)");
  std::smatch m;
  if (!std::regex_match(text, m, pattern)) bad_input("", "--size " + text + ": expected WIDTHxHEIGHT, e.g. 1280x720");
  const long long w = std::stoll(m[1].str()), h = std::stoll(m[2].str());
  if (w < 1 || h < 1) bad_input("", "--size " + text + ": width and height must be at least 1");
  if (w > kMaxImageSide || h > kMaxImageSide || w * h > kMaxImagePixels) {
    bad_input("", "--size " + text + ": " + std::to_string(w * h) + " pixels is more than the " +
                      std::to_string(kMaxImagePixels) + " (16384x16384) an image may have, or a side exceeds " +
                      std::to_string(kMaxImageSide));
  }
  return {static_cast<int>(w), static_cast<int>(h)};
}

std::vector<double> parse_camera(const std::string& text) {
  const std::vector<double> values = parse_number_list("--camera", text);
  if (values.size() != 3 && values.size() != 6 && values.size() != 7) {
    bad_input("", "--camera " + text + ": expected px,py,pz[,tx,ty,tz[,fov]] (3, 6 or 7 numbers), got " +
                      std::to_string(values.size()));
  }
  return values;
}

ImageFormat choose_format(const RenderOptions& o) {
  const std::optional<ImageFormat> from_path = image_format_from_path(o.output);
  if (!o.format.empty()) {
    const std::optional<ImageFormat> named = image_format_from_name(o.format);
    if (!named) bad_input("", "--format " + o.format + ": unknown format (png, png16, exr, tif, jpg)");
    // png16 goes into a .png file; otherwise an extension naming another format is a mistake.
    const bool both_png = (*named == ImageFormat::Png || *named == ImageFormat::Png16) && from_path == ImageFormat::Png;
    if (from_path && *from_path != *named && !both_png) {
      bad_input(o.output, "--format " + o.format + " does not match the file extension " +
                              std::filesystem::path(o.output).extension().string());
    }
    return *named;
  }
  if (!from_path) {
    bad_input(o.output, "cannot tell the image format from the extension '" +
                            std::filesystem::path(o.output).extension().string() +
                            "' (png, exr, tif, jpg); use --format");
  }
  return *from_path;
}

// Writes the override into the graph itself, so the picture and the graph it carries agree.
void apply_camera(Graph& graph, const NodeLibrary& library, const std::vector<double>& camera) {
  Node* output = graph.find(graph.output);
  const NodeDef* def = output != nullptr ? library.find(output->type) : nullptr;
  const bool has_camera = def != nullptr && def->find_param("camera_position") && def->find_param("camera_target") &&
                          def->find_param("fov");
  if (!has_camera) bad_input("", "--camera: the output node has no camera_position/camera_target/fov params");
  output->params["camera_position"] = std::vector<double>(camera.begin(), camera.begin() + 3);
  if (camera.size() >= 6) output->params["camera_target"] = std::vector<double>(camera.begin() + 3, camera.begin() + 6);
  if (camera.size() == 7) output->params["fov"] = camera[6];
}

int list_devices() {
  for (const GlDeviceInfo& d : list_gl_devices()) {
    std::cout << d.name << ": " << (d.usable ? d.renderer : "unusable: " + d.renderer)
              << (d.usable && d.software ? " [software]" : "") << '\n';
  }
  try {
    HeadlessGlContext context;
    std::cout << "render uses: " << context.device_name() << " (" << context.renderer() << ")\n";
  } catch (const GlError& e) {
    std::cout << "render uses: none (" << e.what() << ")\n";
    return kExitFailure;
  }
  return kExitOk;
}

std::string draw_stats_line(const DrawStats& stats, double budget) {
  std::string sides;
  for (int side : stats.sides) sides += (sides.empty() ? "" : ", ") + std::to_string(side);
  char line[256];
  std::snprintf(line, sizeof line,
                "draws: %lld, slowest %.1f ms (piece side %d), slowest at the final side %.1f ms, budget %.0f ms; "
                "piece sides used: %s; recoveries: %d",
                stats.draws, stats.slowest_draw_seconds * 1e3, stats.slowest_draw_side,
                stats.slowest_at_final_side_seconds * 1e3, budget * 1e3, sides.c_str(), stats.recoveries);
  return line;
}

// "samples per tile (x,y from the top left): 0,0 8; 64,0 40; ..." for the tiles this run drew.
std::string tile_samples_line(const std::vector<TileSamples>& tiles) {
  std::string line = "samples per tile (x,y from the top left):";
  for (size_t i = 0; i < tiles.size(); ++i) {
    line += (i == 0 ? " " : "; ") + std::to_string(tiles[i].x) + "," + std::to_string(tiles[i].y) + " " +
            std::to_string(tiles[i].samples);
  }
  return line;
}

void run_bench(Renderer& renderer, const RenderSettings& settings, int frames) {
  renderer.render(settings);  // warm-up: first-use costs (shader JIT, allocation) are not the frame time
  std::vector<double> ms;
  DrawStats stats;
  for (int i = 0; i < frames; ++i) {
    const auto start = std::chrono::steady_clock::now();
    RenderJob job(renderer, settings);
    while (!job.step(1e9)) {
    }  // ends in a read-back, so the GPU work is done when it returns
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
    stats = job.stats();
  }
  std::vector<double> sorted = ms;
  std::sort(sorted.begin(), sorted.end());
  const size_t n = sorted.size();
  const double median = n % 2 ? sorted[n / 2] : 0.5 * (sorted[n / 2 - 1] + sorted[n / 2]);
  std::printf("bench: %dx%d, %d sample(s), tile %d, %d frame(s): median %.1f ms, min %.1f ms per frame\n",
              settings.width, settings.height, settings.samples, settings.tile_size, frames, median, sorted.front());
  std::printf("%s\n", draw_stats_line(stats, settings.draw_budget).c_str());
  RenderSettings counting = settings;  // one unjittered sample of the shader's stats mode
  counting.samples = 1;
  counting.stats = true;
  counting.progress = nullptr;
  std::printf("%s\n", stats_line(summarise_stats(renderer.render(counting))).c_str());
  std::printf("GL_RENDERER: %s\n", renderer.gl_renderer().c_str());
}

std::optional<RenderCheckpoint> read_checkpoint(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) bad_input(path, "cannot open the checkpoint", DiagnosticKind::Io);
  try {
    // The header says how long the file must be: compared with its size before the rest is read.
    std::string bytes(kCheckpointHeaderBytes, '\0');
    in.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    bytes.resize(static_cast<size_t>(in.gcount()));
    const std::uint64_t expected = checkpoint_file_size(bytes);
    std::error_code ec;
    const std::uintmax_t size = std::filesystem::file_size(path, ec);
    if (ec) bad_input(path, "cannot read the checkpoint: " + ec.message(), DiagnosticKind::Io);
    if (size != expected)
      bad_input(path,
                std::string(size < expected ? "the checkpoint is truncated" : "the checkpoint has trailing bytes") +
                    ": its header claims " + std::to_string(expected) + " bytes, the file has " + std::to_string(size));
    bytes.resize(static_cast<size_t>(expected));
    in.read(bytes.data() + kCheckpointHeaderBytes, static_cast<std::streamsize>(expected - kCheckpointHeaderBytes));
    if (static_cast<std::uint64_t>(in.gcount()) != expected - kCheckpointHeaderBytes)
      bad_input(path, "cannot read the checkpoint: it changed while it was read", DiagnosticKind::Io);
    return decode_checkpoint(bytes);
  } catch (const std::invalid_argument& e) {
    bad_input(path, e.what());
  }
  return std::nullopt;
}

// FX_INJECT_DRAW_FAILURE=N makes the Nth draw (from 1) fail as a lost context would, so the
// recovery path can be exercised from outside.
std::function<bool(long long)> injected_failure() {
  const char* text = std::getenv("FX_INJECT_DRAW_FAILURE");
  if (text == nullptr || *text == '\0') return {};
  char* end = nullptr;
  const long long n = std::strtoll(text, &end, 10);
  if (*end != '\0' || n < 1)
    bad_input("", std::string("FX_INJECT_DRAW_FAILURE=") + text + ": expected a draw number from 1");
  return [n](long long draw) { return draw == n - 1; };
}

// Steps the job, writing the checkpoint every so often; false when --stop-after-tiles stopped it.
bool run_job(RenderJob& job, const RenderOptions& o) {
  using Clock = std::chrono::steady_clock;
  auto last_write = Clock::now();
  const auto write = [&] {
    write_file_atomically(o.checkpoint, encode_checkpoint(job.checkpoint()));
    last_write = Clock::now();
  };
  // With --stop-after-tiles a step is one draw, so the render stops right after the tile.
  const double step_seconds = o.stop_after_tiles > 0 ? 0.0 : 0.25;
  while (!job.step(step_seconds)) {
    if (o.stop_after_tiles > 0 && job.progress().tile >= o.stop_after_tiles) {
      if (!o.checkpoint.empty()) write();
      return false;
    }
    if (!o.checkpoint.empty() && std::chrono::duration<double>(Clock::now() - last_write).count() >= o.checkpoint_every)
      write();
  }
  return true;
}

// The code nodes whose loop guard fired in this render (fx/code_node.h), one line each on stderr.
// The picture is written, but it is not the one the graph asks for: exit 1 (docs/code-node.md).
int report_loop_guards(const Renderer& renderer, const std::string& input, int exit_code) {
  const std::vector<LoopGuardHit> hits = renderer.loop_guard_hits();
  for (const LoopGuardHit& hit : hits) {
    Diagnostic d;
    d.file = input;
    d.node_id = hit.node_id;
    d.message = loop_guard_message(hit);
    std::cerr << d.to_string() << '\n';  // g.json: node 'ball': a loop ran past ...
  }
  return hits.empty() ? exit_code : kExitFailure;
}

int render_command(const GlobalOptions& global, const RenderOptions& o) {
  if (o.list_gpus) return list_devices();
  if (o.input.empty()) bad_input("", "render needs a graph file or an image carrying one");
  if (o.output.empty() && o.bench == 0) bad_input("", "render needs -o OUTPUT (or --bench N)");
  if (o.samples < 1 || o.samples > kMaxSamples) {
    bad_input("", "--samples " + std::to_string(o.samples) + ": expected 1.." + std::to_string(kMaxSamples));
  }
  if (!(o.noise >= 0.0) || !std::isfinite(o.noise))
    bad_input("", "--noise: expected a relative noise threshold, e.g. 0.02 (0 = every tile takes --samples)");
  if (o.min_samples < 2 || o.min_samples > kMaxSamples)
    bad_input("", "--min-samples " + std::to_string(o.min_samples) + ": expected 2.." + std::to_string(kMaxSamples));
  if (o.tile < 1) bad_input("", "--tile " + std::to_string(o.tile) + ": expected a tile side of at least 1 pixel");
  if (o.bench < 0) bad_input("", "--bench " + std::to_string(o.bench) + ": expected a number of frames");
  if (!std::isfinite(o.time)) bad_input("", "--time: expected a finite number of seconds");
  if (!(o.draw_budget >= 0.0) || !std::isfinite(o.draw_budget))
    bad_input("", "--draw-budget: expected seconds per draw (0 = untimed)");
  if (!(o.checkpoint_every > 0.0)) bad_input("", "--checkpoint-every: expected a positive number of seconds");
  if (o.stop_after_tiles < 0) bad_input("", "--stop-after-tiles: expected a number of tiles");
  if (!o.checkpoint.empty()) check_output_writable(o.checkpoint);
  const std::optional<RenderCheckpoint> resumed = o.resume.empty() ? std::nullopt : read_checkpoint(o.resume);
  const std::function<bool(long long)> fail_draw = injected_failure();
  PassSet passes = kBeautyOnly;
  try {
    passes = parse_passes(o.passes);
  } catch (const std::invalid_argument& e) {
    bad_input("", e.what());
  }
  const bool aovs = passes != kBeautyOnly;
  if (aovs && (!o.checkpoint.empty() || !o.resume.empty()))
    bad_input("", "--passes " + o.passes +
                      ": a checkpoint keeps the beauty only; render the passes without --checkpoint/--resume");
  const auto [width, height] = parse_size(o.size);
  std::optional<ImageFormat> format;
  if (!o.output.empty()) {
    format = choose_format(o);
    if (aovs && *format != ImageFormat::Exr) {
      bad_input(o.output, "--passes " + o.passes + ": only an EXR holds passes beyond the beauty (write OUT.exr)");
    }
    make_sequence_folder(o.output);
    check_output_writable(o.output);
  }

  // Everything about the input is checked before a GL context is made: bad input is exit 2
  // whether or not this machine can render.
  NodeLibrary library = load_node_library(global);
  Graph graph = load_graph_input(o.input, library);
  if (!o.camera.empty()) apply_camera(graph, library, parse_camera(o.camera));
  // What the image will carry must be what a reader takes back (image_io.h): refused before the render.
  if (format && format_carries_graph(*format)) {
    const size_t graph_bytes = serialize_graph_compact(graph).size();
    if (graph_bytes > kMaxGraphFileBytes)
      bad_input(o.input, "the graph is " + std::to_string(graph_bytes) + " bytes as compact JSON, more than the " +
                             std::to_string(kMaxGraphFileBytes / (1024 * 1024)) + " MiB a graph file may be, so a " +
                             std::string(image_format_name(*format)) +
                             " could not carry it back: write a tif or jpg, which carry no graph");
  }
  // A final render never changes a param, so bake them: constants let the GLSL compiler fold
  // and unroll the fractal loops (0.6 -> 0.4 of a hand-written shader's time; PERFORMANCE.md).
  GeneratedShader shader = naming_file(o.input, [&] {
    return generate_shader(graph, library, {Target::Glsl, !o.uniforms});
  });
  std::optional<SequenceOptions> sequence = plan_sequence(graph, o.output, o.frames, o.shard, o.resume_frames, o.video);
  if (o.list_frames) return list_sequence_frames(sequence);
  if (sequence && aovs) bad_input(o.output, "--passes " + o.passes + ": one picture only, not a frame sequence");

  auto context = std::make_unique<HeadlessGlContext>();
  Renderer renderer;
  // A lost context is replaced by a fresh one; the renderer rebuilds its state in it.
  renderer.set_context_reset([&context] {
    context.reset();
    context = std::make_unique<HeadlessGlContext>();
  });
  // No node declares a bound: probe one (fx/bound_probe.h) on a copy, so the picture carries the
  // graph as written. A render never moves a param, so the probed sphere holds for all of it.
  Graph bounded = graph;
  const ProbedBound bound = apply_probed_bound(bounded, library, !o.no_probe);
  if (bound.kind == ProbedBound::Kind::Probed)
    shader = naming_file(o.input, [&] { return generate_shader(bounded, library, {Target::Glsl, !o.uniforms}); });
  // Name the graph file on driver errors, as `fxplorer check` does for glslang's.
  naming_file(o.input, [&] { renderer.set_shader(shader); });

  RenderSettings settings;
  settings.width = width;
  settings.height = height;
  settings.samples = o.samples;
  settings.tile_size = o.tile;
  settings.time = o.time;
  settings.draw_budget = o.draw_budget;
  settings.fail_draw = fail_draw;
  settings.cone_prepass = !o.no_cone;
  settings.noise = o.noise;
  settings.min_samples = o.min_samples;
  // EXR holds light, not a picture: the linear mean, which a compositor grades itself.
  settings.linear = format == ImageFormat::Exr;
  settings.aovs = aovs;
  // Tiles resolve with the display transform alone (RenderSettings::display).
  settings.display = naming_file(o.input, [&] {
    return generate_shader(graph, library, {Target::Display, !o.uniforms});
  });
  if (o.bench > 0) {
    run_bench(renderer, settings, o.bench);
    std::printf("%s\n", bound.line().c_str());
    if (o.output.empty()) return kExitOk;
  }

  if (sequence) {
    sequence->format = *format;
    sequence->quiet = o.quiet;
    sequence->generator = version_line();
    return report_loop_guards(renderer, o.input, render_sequence(renderer, graph, shader, settings, *sequence));
  }

  // One picture of an animated graph shows its tracks at --time.
  AnimatedUniforms(graph, shader).apply(renderer, graph.animation ? graph.animation->wrap_time(o.time) : o.time);
  ProgressLine bar;
  if (!o.quiet && ::isatty(STDERR_FILENO))
    settings.progress = [&bar, adaptive = o.noise > 0.0](const RenderProgress& p) {
      std::string position = "tile " + std::to_string(std::min(p.tile + 1, p.tiles)) + "/" + std::to_string(p.tiles);
      // Adaptive: how many finished tiles stopped early, and the samples drawn so far.
      if (adaptive)
        position += ", " + std::to_string(p.converged) + "/" + std::to_string(p.tile) + " converged, " +
                    std::to_string(p.passes_done) + " tile samples";
      bar.update(p.passes_done, p.passes_total, position, p.seconds);
    };
  RenderJob job(renderer, settings);
  if (resumed) {
    try {
      job.resume(*resumed);
    } catch (const std::invalid_argument& e) {
      bad_input(o.resume, std::string(e.what()) + "; render it with the graph and options it was made with");
    }
  }
  const bool finished = run_job(job, o);
  bar.finish();
  if (o.draw_stats) {
    std::cerr << "fxplorer render: " << draw_stats_line(job.stats(), settings.draw_budget) << '\n';
    std::cerr << "fxplorer render: " << tile_samples_line(job.tile_samples()) << '\n';
  }
  if (!finished) {
    std::cerr << "fxplorer render: stopped after " << job.progress().tile << " tile(s) (--stop-after-tiles)"
              << (o.checkpoint.empty() ? "" : "; checkpoint " + o.checkpoint) << '\n';
    return kExitFailure;
  }
  const Image image = job.take_image();
  const AovImage aov_image = job.take_aovs();

  ImageMetadata metadata;
  metadata.graph_json = serialize_graph_compact(graph);
  metadata.generator = version_line();
  metadata.linear = settings.linear;
  if (aovs) write_exr_passes(image, aov_image, passes, o.output, metadata);
  else write_image(image, o.output, *format, metadata);
  if (!o.checkpoint.empty()) {
    std::error_code ec;
    std::filesystem::remove(o.checkpoint, ec);  // the picture is whole: nothing left to resume
  }
  if (!o.quiet && !format_carries_graph(*format)) {
    std::cerr << o.output << ": note: " << image_format_name(*format)
              << " files do not carry the graph (png and exr do)\n";
  }
  return report_loop_guards(renderer, o.input, kExitOk);
}

}  // namespace

void register_render(CLI::App& app, const GlobalOptions& global, CommandBody& run) {
  auto options = std::make_shared<RenderOptions>();
  CLI::App* cmd = app.add_subcommand("render", kRenderAbout);
  cmd->add_option("input", options->input, "Graph file, or a PNG/EXR render carrying its graph")
      ->type_name("GRAPH.json|IMAGE.png");
  cmd->add_option("-o,--output", options->output, "Image to write; the extension picks the format")
      ->type_name("OUT.png");
  cmd->add_option("--size", options->size, "Image size")->type_name("WxH")->capture_default_str();
  cmd->add_option("--samples", options->samples,
                  "Jittered samples per pixel (1 = raw, unantialiased); the most a tile takes with --noise")
      ->capture_default_str();
  cmd->add_option("--noise", options->noise,
                  "Adaptive sampling: a tile stops once every pixel's standard error of the mean luminance, "
                  "relative to the mean + 0.01, is below T (e.g. 0.02); 0 = off")
      ->type_name("T")
      ->capture_default_str();
  cmd->add_option("--min-samples", options->min_samples, "With --noise: samples every tile takes before it may stop")
      ->type_name("M")
      ->capture_default_str();
  cmd->add_option("--tile", options->tile, "Tile side in pixels: bounds the time of each GPU draw")
      ->capture_default_str();
  cmd->add_option("--time", options->time, "Time in seconds, for animated params")->capture_default_str();
  cmd->add_option("--camera", options->camera, "Camera position[, target[, vertical fov in degrees]]")
      ->type_name("px,py,pz[,tx,ty,tz[,fov]]");
  cmd->add_option("--passes", options->passes,
                  "EXR passes, comma-separated: " + render_pass_names() +
                      " (channels R,G,B,A Z N.X.. albedo.R.. P.X.. steps.Y A; docs/architecture.md)")
      ->type_name("LIST")
      ->capture_default_str();
  cmd->add_option("--format", options->format, "png, png16, exr, tif or jpg (default: from the extension)");
  cmd->add_flag("-q,--quiet", options->quiet, "No progress bar or notes");
  cmd->add_flag("--uniforms", options->uniforms, "Keep params as uniforms (as the viewer does) instead of baking them");
  cmd->add_option("--bench", options->bench, "Render N frames after a warm-up; print median and min ms per frame")
      ->type_name("N");
  cmd->add_flag("--no-cone", options->no_cone,
                "March every camera ray from the camera: no cone pre-pass (multi-resolution first hit)");
  cmd->add_flag("--no-probe-bound", options->no_probe,
                "Leave a scene whose nodes declare no bound unbounded (no probe of the field on the GPU)");
  cmd->add_option("--draw-budget", options->draw_budget,
                  "Seconds one GPU draw may take; slower draws halve the piece side (0 = untimed)")
      ->capture_default_str();
  cmd->add_flag("--draw-stats", options->draw_stats,
                "Print the slowest draw, the piece sides used and the samples each tile took");
  cmd->add_option("--checkpoint", options->checkpoint,
                  "Save the finished tiles to FILE now and then (removed when done)")
      ->type_name("FILE");
  cmd->add_option("--checkpoint-every", options->checkpoint_every, "Seconds between checkpoint writes")
      ->capture_default_str();
  CLI::Option* resume =
      cmd->add_option("--resume", options->resume,
                      "Continue the render a checkpoint FILE holds; alone, skip a sequence's complete frames")
          ->type_name("[FILE]")
          ->expected(0, 1);
  cmd->add_option("--frames", options->frames,
                  "Frames of the animation to render (default: all when -o has a %04d pattern)")
      ->type_name("A-B[:STEP]|N");
  cmd->add_option("--shard", options->shard, "Render every N-th of those frames, starting at the I-th (job arrays)")
      ->type_name("I/N");
  cmd->add_flag("--list-frames", options->list_frames, "Print the frame numbers the sequence would render, one a line");
  cmd->add_option("--video", options->video, "Encode the frames into this video afterwards (ffmpeg, H.264)")
      ->type_name("OUT.mp4");
  cmd->add_option("--stop-after-tiles", options->stop_after_tiles,
                  "Testing: stop after N tiles, as a crash would, leaving the checkpoint")
      ->type_name("N");
  cmd->add_flag("--gpu", options->list_gpus, "List the headless GL devices and the one render would use");
  cmd->callback([&run, &global, options, resume] {
    options->resume_frames = resume->count() > 0 && options->resume.empty();
    run = [&global, options] { return render_command(global, *options); };
  });
}

Graph load_graph_input(const std::string& input, const NodeLibrary& library) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(input, ec)) bad_input(input, "no such file", DiagnosticKind::Io);
  if (!looks_like_image_file(input)) return load_graph_file(input, library);
  std::optional<std::string> embedded;
  try {
    embedded = read_embedded_graph(input);
  } catch (const std::exception& e) {
    bad_input(input, e.what());
  }
  if (!embedded) bad_input(input, "the image carries no fxplorer graph (only fxplorer's PNG and EXR renders do)");
  return parse_graph(*embedded, input, library);
}

}  // namespace fx::cli
