// SPDX-License-Identifier: MIT
// What the subcommands share: loading the node library, printing and raising input errors,
// checking outputs, parsing option values.
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <unordered_map>

#include "commands.h"
#include "fx/atomic_write.h"
#include "fx/codegen.h"
#include "fx/group.h"

#ifndef FX_VERSION
#define FX_VERSION "unknown"
#endif

namespace fx::cli {

NodeLibrary load_node_library(const GlobalOptions& global, std::vector<Diagnostic>* problems) {
  NodeLibrary library = NodeLibrary::builtin();
  std::vector<Diagnostic> found = library.problems();
  std::vector<std::string> dirs;
  // The per-user folder "save group as node" writes to (fx/group.h), when it exists.
  if (std::error_code ec; !std::getenv("FXPLORER_NODES") && std::filesystem::is_directory(user_node_folder(), ec))
    dirs.push_back(user_node_folder().string());
  if (const char* env = std::getenv("FXPLORER_NODES")) {
    std::stringstream list(env);
    for (std::string dir; std::getline(list, dir, ':');)
      if (!dir.empty()) dirs.push_back(dir);
  }
  dirs.insert(dirs.end(), global.node_dirs.begin(), global.node_dirs.end());
  for (const auto& dir : dirs) library.add_directory(dir, found);
  // A folder or file that cannot be read says what is skipped itself; a node file's own
  // problem is the file's, and the file is left out.
  std::vector<Diagnostic> unreadable, malformed;
  for (const Diagnostic& d : found) (d.kind == DiagnosticKind::Io ? unreadable : malformed).push_back(d);
  print_diagnostics(unreadable, 0, "warning: ");
  print_diagnostics(malformed, 0, "warning: ", " (node file skipped)");
  if (problems) problems->insert(problems->end(), found.begin(), found.end());
  return library;
}

namespace {
// A message quotes names from the input, which may hold newlines or escape sequences: one
// problem stays one line, and nothing reaches the terminal as a control character.
std::string one_line(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\n') out += "\\n";
    else if (c == '\r') out += "\\r";
    else if (c == '\t') out += "\\t";
    else if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) out += '?';
    // A C1 control in UTF-8 (U+0080..U+009F): some terminals read U+009B as ESC [.
    else if (static_cast<unsigned char>(c) == 0xc2 && i + 1 < text.size() &&
             (static_cast<unsigned char>(text[i + 1]) & 0xe0) == 0x80) {
      out += '?';
      ++i;
    } else out += c;
  }
  return out;
}
}  // namespace

void print_diagnostics(const std::vector<Diagnostic>& diagnostics, size_t omitted, std::string_view prefix,
                       std::string_view suffix) {
  std::unordered_map<std::string, size_t> found;
  std::vector<std::string> files;  // in order of first appearance
  for (const auto& d : diagnostics) {
    auto [it, first] = found.try_emplace(d.file, 0);
    if (first) files.push_back(d.file);
    if (++it->second <= kMaxDiagnosticsPerFile) std::cerr << prefix << one_line(d.to_string()) << suffix << '\n';
  }
  if (omitted > 0) {
    const std::string file = diagnostics.empty() ? "" : diagnostics.back().file;
    if (found.try_emplace(file, 0).second) files.push_back(file);
    found[file] += omitted;
  }
  for (const auto& file : files) {
    const size_t count = found[file];
    if (count <= kMaxDiagnosticsPerFile) continue;
    const std::string more = std::to_string(count - kMaxDiagnosticsPerFile) + " more problems";
    std::cerr << prefix
              << (file.empty() ? "... and " + more : one_line(file) + ": ... and " + more + " in " + one_line(file))
              << '\n';
  }
}

void print_failure(std::string_view what) { std::cerr << "fxplorer: " << one_line(what) << '\n'; }

void bad_input(const std::string& file, const std::string& message, DiagnosticKind kind) {
  Diagnostic d;
  d.file = file;
  d.message = message;
  d.kind = file.empty() && kind == DiagnosticKind::Other ? DiagnosticKind::Option : kind;
  throw InputError({d});
}

void check_output_writable(const std::string& output) {
  namespace fs = std::filesystem;
  const fs::path path(output);
  const fs::path dir = path.parent_path().empty() ? fs::path(".") : path.parent_path();
  std::error_code ec;
  constexpr DiagnosticKind io = DiagnosticKind::Io;
  if (fs::is_directory(path, ec)) bad_input(output, "the output is a folder, not a file", io);
  // A pipe, a terminal or a device (`-o /dev/stdout`) is written to, not replaced: its folder
  // need not be writable, only it (write_atomically).
  if (const auto status = fs::status(path, ec); !ec && fs::exists(status) && !fs::is_regular_file(status)) {
    if (::access(path.c_str(), W_OK) != 0) bad_input(output, "cannot write: " + std::string(std::strerror(errno)), io);
    return;
  }
  if (!fs::is_directory(dir, ec)) bad_input(output, "cannot write: folder " + dir.string() + " does not exist", io);
  if (::access(dir.c_str(), W_OK) != 0)
    bad_input(output, "cannot write: folder " + dir.string() + " is not writable", io);
  if (fs::exists(path, ec) && ::access(path.c_str(), W_OK) != 0)
    bad_input(output, "cannot write: file is read-only", io);
}

void write_output(const std::string& output, std::string_view bytes) {
  check_output_writable(output);
  write_file_atomically(output, bytes);
}

std::string program_version() { return std::string("fxplorer ") + FX_VERSION; }
std::string version_line() { return program_version() + " (" + kGeneratorVersion + ")"; }

std::vector<double> parse_number_list(const std::string& option, const std::string& text) {
  std::vector<double> values;
  std::stringstream list(text);
  for (std::string item; std::getline(list, item, ',');) {
    try {
      size_t used = 0;
      const double v = std::stod(item, &used);
      if (item.find_first_not_of(" \t", used) != std::string::npos || !std::isfinite(v))
        throw std::invalid_argument(item);
      values.push_back(v);
    } catch (const std::exception&) {
      bad_input("", option + " " + text + ": '" + item + "' is not a number");
    }
  }
  return values;
}

}  // namespace fx::cli
