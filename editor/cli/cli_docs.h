// SPDX-License-Identifier: MIT
#pragma once
// The manual page and the bash completion, written from the command line's own CLI11
// definitions, so neither can drift from what `fxplorer --help` says. The build runs
// `fxplorer-gl --man-page` and `fxplorer-gl --bash-completion` (editor/CMakeLists.txt) and
// installs what they print; fxplorer-gl because it defines every command's options (the light
// fxplorer only forwards the GL commands).
#include <string>

#include <CLI/CLI.hpp>

namespace fx::cli {

struct ManPageInfo {
  std::string version;  // "0.1.0"
  std::string date;     // the release's date, "2026-12-24" (CMake's FX_RELEASE_DATE)
};

// fxplorer(1) in roff (man(7) macros): NAME, SYNOPSIS, DESCRIPTION, one subsection per command
// with its arguments and options, EXIT STATUS, ENVIRONMENT, FILES, SEE ALSO.
std::string man_page(const CLI::App& app, const ManPageInfo& info);

// A bash script that completes fxplorer's commands, each command's options, the choices of an
// option that has them (--target), and files by the type an argument names (GRAPH.json: .json
// files, OUT.png: .png files, DIR: folders).
std::string bash_completion(const CLI::App& app);

// The two hidden flags the build uses, `--man-page` and `--bash-completion`, alone on the command
// line: prints the text and returns true. Anything else: false.
bool print_cli_docs_if_asked(int argc, char** argv, const CLI::App& app, const ManPageInfo& info);

}  // namespace fx::cli
