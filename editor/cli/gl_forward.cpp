// SPDX-License-Identifier: MIT
// The light fxplorer's side of the executable split: check, compile, nodes and tidy run here
// (JSON, the code generator and glslang only, so it starts in milliseconds); render, extract,
// view, mesh and video run in fxplorer-gl, which links GL, OpenImageIO, GLFW and the viewer. This file
// stands in for their cmd_<name>.cpp: the same subcommand names and descriptions, so help and
// errors read as before, and any command line that names one is handed to fxplorer-gl whole.
// So is a compile that bakes a graph whose bound only a GL probe can give (baked_bound.h).
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <string_view>

#include "baked_bound.h"
#include "commands.h"
#include "fx/scene_bound.h"

namespace fx::cli {
namespace {

constexpr std::string_view kGlCommands[] = {"render", "extract", "view", "mesh", "video", "thumbnails", "thumbnail"};

// Beside fxplorer in a build tree; in an installed prefix, <prefix>/libexec/fxplorer/fxplorer-gl
// (FX_GL_DIR_FROM_BINDIR, relative, so the prefix can move): it is no command of its own.
std::filesystem::path installed_gl_binary(const std::filesystem::path& dir) {
  return (dir / FX_GL_DIR_FROM_BINDIR / "fxplorer-gl").lexically_normal();
}
std::filesystem::path gl_binary(char** argv) {
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  const std::filesystem::path dir = (ec ? std::filesystem::path(argv[0]) : self).parent_path();
  if (!std::filesystem::exists(dir / "fxplorer-gl", ec) && std::filesystem::exists(installed_gl_binary(dir), ec))
    return installed_gl_binary(dir);
  return dir / "fxplorer-gl";  // also what the error names when neither is there
}

[[noreturn]] void exec_gl_binary(char** argv) {
  const std::filesystem::path gl = gl_binary(argv);
  // argv[0] stays as the user typed it: CLI11 names the program after it in usage lines.
  ::execv(gl.c_str(), argv);
  const int error = errno;
  print_failure("cannot start " + gl.string() + " (or " + installed_gl_binary(gl.parent_path()).string() +
                "): " + std::strerror(error));
  std::exit(kExitFailure);
}

char** g_argv = nullptr;  // the command line, kept by run_gl_command_if_named

// A subcommand that only forwards. It is never chosen when run_gl_command_if_named ran first;
// the callback keeps it right if it ever is.
void register_forward(CLI::App& app, const char* name, const char* about, CommandBody& run) {
  CLI::App* cmd = app.add_subcommand(name, about);
  cmd->allow_extras();
  cmd->callback([&run] { run = []() -> int { exec_gl_binary(g_argv); }; });
}

}  // namespace

void run_gl_command_if_named(int argc, char** argv) {
  g_argv = argv;
  // CLI11 takes a token that equals a subcommand name as that subcommand wherever it stands (an
  // option value included), so any such token before "--" means fxplorer-gl must parse the line.
  // The manual page and the completion list every command's options: fxplorer-gl defines them.
  if (argc == 2 && (std::string_view(argv[1]) == "--man-page" || std::string_view(argv[1]) == "--bash-completion"))
    exec_gl_binary(argv);
  for (int i = 1; i < argc; ++i) {
    const std::string_view arg = argv[i];
    if (arg == "--") break;
    for (std::string_view name : kGlCommands)
      if (arg == name) exec_gl_binary(argv);
  }
}

// A graph whose bound only a probe can give: fxplorer-gl runs the same command line with a GL
// context (nothing has been written yet). Without it, the note and the unbounded shader.
Graph graph_to_bake(const Graph& graph, const NodeLibrary& library, const std::string& file, bool probe,
                    std::string* line) {
  if (line) line->clear();
  if (!probe || g_argv == nullptr || scene_bound_source(graph, library) != SceneBoundSource::Unbounded) return graph;
  const std::filesystem::path gl = gl_binary(g_argv);
  ::execv(gl.c_str(), g_argv);
  std::cerr << file << ": note: no GL context for the bound probe (cannot start " << gl.string() << ": "
            << std::strerror(errno) << "); the shader marches unbounded\n";
  return graph;
}

void register_render(CLI::App& app, const GlobalOptions&, CommandBody& run) {
  register_forward(app, "render", kRenderAbout, run);
}
void register_extract(CLI::App& app, const GlobalOptions&, CommandBody& run) {
  register_forward(app, "extract", kExtractAbout, run);
}
void register_view(CLI::App& app, const GlobalOptions&, CommandBody& run) {
  register_forward(app, "view", kViewAbout, run);
}
void register_mesh(CLI::App& app, const GlobalOptions&, CommandBody& run) {
  register_forward(app, "mesh", kMeshAbout, run);
}
void register_video(CLI::App& app, const GlobalOptions&, CommandBody& run) {
  register_forward(app, "video", kVideoAbout, run);
}
void register_thumbnail(CLI::App& app, const GlobalOptions&, CommandBody& run) {
  register_forward(app, "thumbnail", kThumbnailAbout, run);
}
void register_thumbnails(CLI::App& app, const GlobalOptions&, CommandBody& run) {
  register_forward(app, "thumbnails", kThumbnailsAbout, run);
}

}  // namespace fx::cli
