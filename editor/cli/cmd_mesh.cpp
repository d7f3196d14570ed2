// SPDX-License-Identifier: MIT
// fxplorer mesh: a graph's distance field -> a glTF 2.0 triangle mesh (.glb, or .gltf + .bin).
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "commands.h"
#include "fx/codegen.h"
#include "fx/gl_context.h"
#include "fx/graph_io.h"
#include "fx/mesh.h"
#include "fx/renderer.h"
#include "progress_line.h"

namespace fx::cli {
namespace {

struct MeshOptions {
  std::string input;
  std::string output;
  int resolution = 256;
  std::string bounds = "auto";
  bool colors = false;
  bool gltf = false;
  bool quiet = false;
  double time = 0.0;
};

std::string mebibytes(std::uint64_t bytes) {
  char text[32];
  if (bytes >= (1ull << 30)) std::snprintf(text, sizeof text, "%.1f GiB", static_cast<double>(bytes) / (1ull << 30));
  else std::snprintf(text, sizeof text, "%.0f MiB", static_cast<double>(bytes) / (1ull << 20));
  return text;
}

std::uint64_t physical_memory() {
  const long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGE_SIZE);
  return pages > 0 && page > 0 ? static_cast<std::uint64_t>(pages) * static_cast<std::uint64_t>(page) : 0;
}

void check_resolution(int n) {
  const std::string estimate = "needs about " + mebibytes(mesh_memory_estimate(n));
  if (n < kMinMeshResolution) {
    bad_input("", "--resolution " + std::to_string(n) + ": too small, at least " + std::to_string(kMinMeshResolution) +
                      " cells are needed along the longest side");
  }
  if (n > kMaxMeshResolution) {
    bad_input("", "--resolution " + std::to_string(n) + ": too large (" + estimate + "); at most " +
                      std::to_string(kMaxMeshResolution));
  }
  const std::uint64_t ram = physical_memory();
  if (ram > 0 && mesh_memory_estimate(n) > ram / 4 * 3) {
    bad_input("", "--resolution " + std::to_string(n) + ": too large for this machine's memory (" + estimate + ", " +
                      mebibytes(ram) + " installed)");
  }
}

std::optional<Box3> parse_bounds(const std::string& text) {
  if (text == "auto") return std::nullopt;
  const std::vector<double> v = parse_number_list("--bounds", text);
  if (v.size() != 6) {
    bad_input("", "--bounds " + text + ": expected auto or xmin,ymin,zmin,xmax,ymax,zmax (6 numbers), got " +
                      std::to_string(v.size()));
  }
  Box3 box;
  for (size_t a = 0; a < 3; ++a) {
    box.min[a] = v[a];
    box.max[a] = v[a + 3];
    if (!(box.max[a] > box.min[a])) bad_input("", "--bounds " + text + ": each max must be greater than its min");
  }
  return box;
}

int mesh_command(const GlobalOptions& global, const MeshOptions& o) {
  if (o.input.empty()) bad_input("", "mesh needs a graph file");
  if (o.output.empty()) bad_input("", "mesh needs -o OUTPUT (.glb, or .gltf with --gltf)");
  check_resolution(o.resolution);
  const std::optional<Box3> bounds = parse_bounds(o.bounds);
  if (!std::isfinite(o.time)) bad_input("", "--time: expected a finite number of seconds");
  const std::filesystem::path output(o.output);
  const std::string ext = output.extension().string();
  if (o.gltf && ext != ".gltf") bad_input(o.output, "--gltf writes a .gltf file (and a .bin beside it)");
  if (!o.gltf && ext != ".glb") bad_input(o.output, "the output must be a .glb file (or .gltf with --gltf)");
  check_output_writable(output.string());
  if (o.gltf) {
    std::filesystem::path bin = output;
    bin.replace_extension(".bin");
    check_output_writable(bin.string());
  }

  // Everything about the input is checked before a GL context is made.
  NodeLibrary library = load_node_library(global);
  std::error_code ec;
  if (!std::filesystem::is_regular_file(o.input, ec)) bad_input(o.input, "no such file", DiagnosticKind::Io);
  const Graph graph = load_graph_file(o.input, library);
  generate_shader(graph, library, {Target::Field, true});  // graph problems are exit 2 before GL

  HeadlessGlContext context;
  MeshSettings settings;
  settings.resolution = o.resolution;
  settings.bounds = bounds;
  settings.colors = o.colors;
  settings.time = o.time;
  ProgressLine bar;
  if (!o.quiet && ::isatty(STDERR_FILENO))
    settings.progress = [&bar](const MeshProgress& p) {
      bar.update(p.slice, p.slices, "slice " + std::to_string(p.slice) + "/" + std::to_string(p.slices), p.seconds);
    };
  MeshResult result;
  try {
    result = naming_file(o.input, [&] { return mesh_graph(graph, library, settings); });
  } catch (const InputError&) {
    bar.finish();
    throw;
  }
  bar.finish();

  const std::string generator = version_line();
  try {
    if (o.gltf) write_mesh_gltf(result.mesh, output, generator);
    else write_mesh_glb(result.mesh, output, generator);
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    // A failure while writing (a full disk) is exit 1, its message naming the file already; a
    // mesh the format cannot hold (over 4 GiB in a .glb) is the request's problem.
    const std::string what = e.what();
    if (what.starts_with(output.string() + ": ") || what.starts_with(o.output + ": ")) throw;
    bad_input(o.output, "cannot write: " + what, DiagnosticKind::Io);
  }
  if (!o.quiet) {
    const Box3& b = result.bounds;
    std::fprintf(stderr, "%s: %zu vertices, %zu triangles, %dx%dx%d cells of %g over [%g, %g, %g] - [%g, %g, %g]\n",
                 o.output.c_str(), result.mesh.vertex_count(), result.mesh.triangle_count(), result.grid.cells[0],
                 result.grid.cells[1], result.grid.cells[2], result.grid.step, b.min[0], b.min[1], b.min[2], b.max[0],
                 b.max[1], b.max[2]);
  }
  return kExitOk;
}

}  // namespace

void register_mesh(CLI::App& app, const GlobalOptions& global, CommandBody& run) {
  auto options = std::make_shared<MeshOptions>();
  CLI::App* cmd = app.add_subcommand("mesh", kMeshAbout);
  cmd->add_option("input", options->input, "Graph file")->type_name("GRAPH.json");
  cmd->add_option("-o,--output", options->output, "Mesh to write: .glb, or .gltf (+ .bin) with --gltf")
      ->type_name("OUT.glb");
  cmd->add_option("--resolution", options->resolution, "Cells along the longest side of the box")
      ->capture_default_str();
  cmd->add_option("--bounds", options->bounds,
                  "Box to mesh; auto: the scene's bounding sphere (the nodes' automatic bound, or bound_radius) or "
                  "[-2,2]^3, shrunk to the surface")
      ->type_name("auto|xmin,ymin,zmin,xmax,ymax,zmax")
      ->capture_default_str();
  cmd->add_flag("--colors", options->colors, "Vertex colours (COLOR_0) from the output node's colour input");
  cmd->add_flag("--gltf", options->gltf, "Write .gltf JSON with a .bin beside it instead of one .glb");
  cmd->add_option("--time", options->time, "Time in seconds, for animated params")->capture_default_str();
  cmd->add_flag("-q,--quiet", options->quiet, "No progress bar or summary");
  cmd->callback([&run, &global, options] { run = [&global, options] { return mesh_command(global, *options); }; });
}

}  // namespace fx::cli
