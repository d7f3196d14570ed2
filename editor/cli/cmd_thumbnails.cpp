// SPDX-License-Identifier: MIT
// fxplorer thumbnails: the Library panel's thumbnails rendered headless into its cache (or a
// folder), for every graph under a folder and, with --node-types, every node type that previews.
// fxplorer thumbnail: one graph's picture at a size, the freedesktop thumbnailer's command
// (editor/desktop/fxplorer.thumbnailer: file managers show graph files by their picture).
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <regex>

#include "commands.h"
#include "fx/gl_context.h"
#include "fx/graph_io.h"
#include "fx/renderer.h"
#include "model/library_index.h"
#include "thumbnail_render.h"

namespace fx::cli {
namespace {
namespace fs = std::filesystem;

constexpr int kMaxThumbnailSide = 4096;
constexpr int kMaxThumbnailSamples = 4096;

struct ThumbnailOptions {
  std::string dir;
  std::string size = std::to_string(editor::kThumbnailWidth) + "x" + std::to_string(editor::kThumbnailHeight);
  int samples = kThumbnailSamples;
  std::string output;
  bool node_types = false;
};

std::pair<int, int> parse_thumbnail_size(const std::string& text) {
  std::smatch m;
  if (!std::regex_match(text, m, std::regex(R"(\s*(\d{1,5})\s*[xX]\s*(\d{1,5})\s*)")))
    bad_input("", "--size " + text + ": expected WIDTHxHEIGHT, e.g. 128x96");
  const int w = std::stoi(m[1]), h = std::stoi(m[2]);
  if (w < 1 || h < 1 || w > kMaxThumbnailSide || h > kMaxThumbnailSide)
    bad_input("", "--size " + text + ": each side from 1 to " + std::to_string(kMaxThumbnailSide));
  return {w, h};
}

int thumbnails_command(const GlobalOptions& global, const ThumbnailOptions& o) {
  if (o.dir.empty() && !o.node_types) bad_input("", "thumbnails needs a folder of graphs (or --node-types)");
  if (o.samples < 1 || o.samples > kMaxThumbnailSamples)
    bad_input("", "--samples " + std::to_string(o.samples) + ": expected 1.." + std::to_string(kMaxThumbnailSamples));
  const auto [width, height] = parse_thumbnail_size(o.size);
  std::error_code ec;
  if (!o.dir.empty() && !fs::is_directory(o.dir, ec)) bad_input(o.dir, "no such folder of graphs", DiagnosticKind::Io);
  const fs::path out_dir = o.output.empty() ? editor::thumbnail_cache_dir() : fs::path(o.output);
  if (out_dir.empty()) bad_input("", "no thumbnail folder: set XDG_CACHE_HOME or HOME, or pass -o OUTDIR");
  if (fs::create_directories(out_dir, ec); !fs::is_directory(out_dir, ec))
    bad_input(out_dir.string(), "cannot make the thumbnail folder", DiagnosticKind::Io);
  check_output_writable((out_dir / ".fxplorer-thumbnail").string());

  const NodeLibrary library = load_node_library(global);
  std::vector<editor::LibraryEntry> entries;
  if (!o.dir.empty()) {
    std::vector<Diagnostic> skipped;  // unreadable parts of the folder: warned, the rest rendered
    entries = editor::list_graph_entries(o.dir, editor::LibrarySection::Examples, library, width, height, &skipped);
    print_diagnostics(skipped, 0, "warning: ");
  }
  if (o.node_types)
    for (auto& e : editor::list_node_entries(library, width, height)) entries.push_back(std::move(e));

  std::unique_ptr<HeadlessGlContext> context;
  std::unique_ptr<Renderer> renderer;
  bool bad = false, failed = false;
  int rendered = 0, cached = 0;
  for (const editor::LibraryEntry& e : entries) {
    const std::string name = e.node_type.empty() ? e.path.string() : "node " + e.node_type;
    if (!e.error.empty()) {  // bad input: named, and the others go on
      std::cerr << e.error << '\n';
      bad = true;
      continue;
    }
    const fs::path target = editor::thumbnail_path(out_dir, e.key);
    if (read_cached_thumbnail(target, width, height)) {
      std::cout << name << ": cached " << target.string() << '\n';
      ++cached;
      continue;
    }
    try {
      const auto start = std::chrono::steady_clock::now();
      const GeneratedShader shader = naming_file(e.path.string(), [&] { return thumbnail_shader(*e.graph, library); });
      if (!renderer) {  // no GL context while everything is cached
        context = std::make_unique<HeadlessGlContext>();
        renderer = std::make_unique<Renderer>();
      }
      naming_file(e.path.string(), [&] { renderer->set_shader(shader); });
      write_thumbnail(render_thumbnail(*renderer, *e.graph, library, width, height, o.samples), target,
                      serialize_graph_compact(*e.graph));
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      char took[32];
      std::snprintf(took, sizeof took, " (%.2f s)", seconds);
      std::cout << name << ": rendered " << target.string() << took << '\n';
      ++rendered;
    } catch (const InputError& err) {
      print_diagnostics(err.diagnostics(), err.omitted());
      bad = true;
    } catch (const GlError&) {
      throw;  // no context: nothing else will render either
    } catch (const std::exception& err) {
      print_failure(name + ": " + err.what());
      failed = true;
    }
  }
  std::cout << rendered << " rendered, " << cached << " cached";
  if (bad || failed) std::cout << ", some failed (above)";
  std::cout << '\n';
  return bad ? kExitBadInput : failed ? kExitFailure : kExitOk;
}

struct SingleThumbnailOptions {
  std::string input, output;
  int size = 256;
  int samples = 4;
};

// The file manager asks for a size (its longest side, 128 to 1024 in practice) and reads a PNG:
// the picture is 4:3 like the Library's, so a 4:3 graph fills it.
int thumbnail_command(const GlobalOptions& global, const SingleThumbnailOptions& o) {
  if (o.size < 8 || o.size > kMaxThumbnailSide)
    bad_input("", "--size " + std::to_string(o.size) + ": expected 8.." + std::to_string(kMaxThumbnailSide));
  if (o.samples < 1 || o.samples > kMaxThumbnailSamples)
    bad_input("", "--samples " + std::to_string(o.samples) + ": expected 1.." + std::to_string(kMaxThumbnailSamples));
  check_output_writable(o.output);
  const NodeLibrary library = load_node_library(global);
  const Graph graph = load_graph_input(o.input, library);
  const int width = o.size, height = std::max(1, (o.size * 3 + 2) / 4);
  const GeneratedShader shader = naming_file(o.input, [&] { return thumbnail_shader(graph, library); });
  HeadlessGlContext context;
  Renderer renderer;
  naming_file(o.input, [&] { renderer.set_shader(shader); });
  write_thumbnail(render_thumbnail(renderer, graph, library, width, height, o.samples), o.output,
                  serialize_graph_compact(graph));
  return kExitOk;
}

}  // namespace

void register_thumbnail(CLI::App& app, const GlobalOptions& global, CommandBody& run) {
  auto options = std::make_shared<SingleThumbnailOptions>();
  CLI::App* cmd = app.add_subcommand("thumbnail", kThumbnailAbout);
  cmd->footer(
      "The freedesktop thumbnailer entry (share/thumbnailers/fxplorer.thumbnailer) runs\n"
      "`fxplorer thumbnail --size %s %i %o`; the PNG is SIZE wide and 3/4 as tall, and carries the graph.");
  cmd->add_option("input", options->input, "Graph file, or a PNG or EXR render that carries one")
      ->required()
      ->type_name("GRAPH.json|IMAGE.png");
  cmd->add_option("output", options->output, "The thumbnail to write")->required()->type_name("OUT.png");
  cmd->add_option("-s,--size", options->size, "Width in pixels (the height is 3/4 of it)")->capture_default_str();
  cmd->add_option("--samples", options->samples, "Jittered samples per pixel")->capture_default_str();
  cmd->callback([&run, &global, options] { run = [&global, options] { return thumbnail_command(global, *options); }; });
}

void register_thumbnails(CLI::App& app, const GlobalOptions& global, CommandBody& run) {
  auto options = std::make_shared<ThumbnailOptions>();
  CLI::App* cmd = app.add_subcommand("thumbnails", kThumbnailsAbout);
  cmd->footer(
      "Each thumbnail is <hash>.png, the hash of what it shows (the graph's canonical JSON, or a node's preview\n"
      "graph and node file) and its size: one already there is reported \"cached\" and not rendered again.\n"
      "A graph that does not load or build is named on stderr; the others are still rendered, and the exit\n"
      "code is 2 at the end.");
  cmd->add_option("dir", options->dir, "Folder of graphs, searched recursively")->type_name("DIR");
  cmd->add_option("--size", options->size, "Thumbnail size")->type_name("WxH")->capture_default_str();
  cmd->add_option("--samples", options->samples, "Jittered samples per pixel")->capture_default_str();
  cmd->add_option("-o,--output", options->output,
                  "Folder to write the thumbnails to (default: $XDG_CACHE_HOME/fxplorer/thumbnails)")
      ->type_name("OUTDIR");
  cmd->add_flag("--node-types", options->node_types,
                "Also render the node library's thumbnails (every node type that previews alone)");
  cmd->callback(
      [&run, &global, options] { run = [&global, options] { return thumbnails_command(global, *options); }; });
}

}  // namespace fx::cli
