// SPDX-License-Identifier: MIT
#pragma once
// The fxplorer subcommands. Each lives in its own cmd_<name>.cpp and registers itself on the
// CLI11 app; main.cpp only wires them up and maps exceptions to exit codes.
#include <CLI/CLI.hpp>

#include "fx/graph.h"
#include "fx/node_library.h"

#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace fx::cli {

// Exit codes shared by every command (DESIGN.md): 0 ok, 1 failure while working, 2 bad input.
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;
inline constexpr int kExitBadInput = 2;

// Options every command shares.
struct GlobalOptions {
  std::vector<std::string> node_dirs;  // --nodes DIR (repeatable), plus $FXPLORER_NODES
};

// A command's body: returns the exit code. Throwing fx::InputError maps to 2, other
// std::exception to 1 (main.cpp prints the message).
using CommandBody = std::function<int()>;

// The built-in node library plus --nodes folders and $FXPLORER_NODES (':'-separated). Problems
// in user node files are printed to stderr as warnings; those files are skipped. `problems`,
// when given, receives them too (check turns them into exit code 2).
NodeLibrary load_node_library(const GlobalOptions& global, std::vector<Diagnostic>* problems = nullptr);

// At most this many problems are printed per file; the rest are counted on one more line.
inline constexpr size_t kMaxDiagnosticsPerFile = 50;

// Prints diagnostics to stderr, one line each (control characters escaped), at most
// kMaxDiagnosticsPerFile per file, then "FILE: ... and N more problems in FILE". `omitted`
// counts problems an InputError left out, in the last diagnostic's file. `prefix` and `suffix`
// frame each line ("warning: ", " (node file skipped)").
void print_diagnostics(const std::vector<Diagnostic>& diagnostics, size_t omitted = 0, std::string_view prefix = "",
                       std::string_view suffix = "");

// Prints a failure while working (exit code 1) as one line: "fxplorer: what".
void print_failure(std::string_view what);

// Runs `body`; an InputError from it comes out with `file` on every diagnostic that names no
// file (fx::with_file: the generator's passes know nodes, not files).
template <class Body>
auto naming_file(const std::string& file, Body&& body) -> decltype(body()) {
  try {
    return body();
  } catch (const InputError& e) {
    throw InputError(with_file(e.diagnostics(), file), e.omitted());
  }
}

// "fxplorer 0.1.0 (generator version)": --version, and the generator written into renders and meshes.
std::string version_line();
// "fxplorer 0.1.0": the generator field of the graphs the viewer saves.
std::string program_version();

// Throws an InputError (exit 2) with one diagnostic about `file` ("" for an option: kind Option
// unless told otherwise).
[[noreturn]] void bad_input(const std::string& file, const std::string& message,
                            DiagnosticKind kind = DiagnosticKind::Other);

// Refuses an output that cannot be written before any work is spent on it: a folder, a
// missing or read-only folder, a read-only file. The one rule for every command that writes
// (README "Use"): such an output is bad input, exit 2.
void check_output_writable(const std::string& output);

// Writes a command's text output: check_output_writable (exit 2), then atomically.
void write_output(const std::string& output, std::string_view bytes);

// "1.5, -2,3" -> {1.5, -2, 3}; a non-number is bad input naming the option and the item.
std::vector<double> parse_number_list(const std::string& option, const std::string& text);

// The commands that need GL, OpenImageIO or a window run in the sibling executable fxplorer-gl
// (fxplorer execs it; docs/architecture.md). Their one-line descriptions are here so that the
// light fxplorer lists them in its help without linking them.
inline constexpr const char* kRenderAbout = "Render a graph to an image file, headless (EGL; llvmpipe without a GPU)";
inline constexpr const char* kExtractAbout = "Write the graph a PNG or EXR render, or an exported page, carries";
inline constexpr const char* kViewAbout = "Open the viewer and node editor (hot-reloads the graph file)";
inline constexpr const char* kVideoAbout = "Encode a folder of rendered frames as an H.264 video (Debian's ffmpeg)";
inline constexpr const char* kThumbnailsAbout =
    "Render the Library panel's thumbnails of a folder of graphs into its cache, headless";
inline constexpr const char* kMeshAbout =
    "Mesh a graph's distance field to glTF 2.0 (headless; llvmpipe without a GPU)";

// A graph file, or a PNG/EXR render carrying one (bad input otherwise): render and thumbnail's
// input. fxplorer-gl only (cmd_render.cpp: it reads images).
Graph load_graph_input(const std::string& input, const NodeLibrary& library);

inline constexpr const char* kThumbnailAbout =
    "Render one graph (or a PNG that carries one) to a thumbnail PNG: the file managers' thumbnailer";

// In the light fxplorer: when the command line names render, extract, view or mesh, replaces
// this process with fxplorer-gl next to it (same arguments); returns otherwise.
void run_gl_command_if_named(int argc, char** argv);

void register_check(CLI::App& app, const GlobalOptions& global, CommandBody& run);
void register_compile(CLI::App& app, const GlobalOptions& global, CommandBody& run);
void register_nodes(CLI::App& app, const GlobalOptions& global, CommandBody& run);
void register_render(CLI::App& app, const GlobalOptions& global, CommandBody& run);
void register_extract(CLI::App& app, const GlobalOptions& global, CommandBody& run);
void register_view(CLI::App& app, const GlobalOptions& global, CommandBody& run);
void register_mesh(CLI::App& app, const GlobalOptions& global, CommandBody& run);
void register_tidy(CLI::App& app, const GlobalOptions& global, CommandBody& run);
void register_import(CLI::App& app, const GlobalOptions& global, CommandBody& run);
void register_video(CLI::App& app, const GlobalOptions& global, CommandBody& run);
void register_export(CLI::App& app, const GlobalOptions& global, CommandBody& run);
void register_thumbnails(CLI::App& app, const GlobalOptions& global, CommandBody& run);
void register_thumbnail(CLI::App& app, const GlobalOptions& global, CommandBody& run);

}  // namespace fx::cli
