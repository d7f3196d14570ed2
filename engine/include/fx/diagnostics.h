// SPDX-License-Identifier: MIT
#pragma once
// Problems found in user input (graph files, node files), reported one line each.
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace fx {

// What kind of problem a Diagnostic reports, so that code reacts to the kind (the editor refuses
// a link that would close a cycle) and never to the wording of a message.
enum class DiagnosticKind {
  Other,            // nothing more specific applies
  Io,               // a file missing, unreadable, too large, empty or unwritable
  Syntax,           // not JSON: syntax, nesting too deep, a number beyond double range
  Structure,        // JSON of the wrong shape: format/version, a missing or unknown field, a wrong JSON type
  BadId,            // an id that is not identifier-safe or is used twice
  UnknownNodeType,  // a node type the library does not have
  UnknownParam,     // a param its node type does not declare
  BadValue,         // a param value of the wrong type or shape, or not one of its enum options
  Range,            // a value outside its param's range (or a 32-bit GLSL int)
  BadLink,          // a link to a missing node or port, from an output node, or a second link into an input
  TypeMismatch,     // a link between ports (or into a param) of incompatible types
  Cycle,            // links that form a cycle
  MissingInput,     // a required input of a node the output reaches is not connected
  Output,           // no output node, several, or one that is not an output node
  NodeFile,         // a node file's metadata block, sections or placeholders
  Shader,           // a glslang or GL driver error in the generated shader
  Option,           // a bad command-line option value
  Animation,        // an animation track: unknown node or param, keys out of order, a bad key value
};

// "cycle", "bad_link", ... (stable names, for tests and tools).
std::string_view diagnostic_kind_name(DiagnosticKind kind);

struct Diagnostic {
  std::string file;     // the file the problem is in ("" when not from a file)
  int line = 0;         // 1-based line in that file, 0 when unknown
  int column = 0;       // 1-based column, 0 when unknown
  std::string node_id;  // the node concerned, "" when none
  std::string pointer;  // JSON pointer into the graph, e.g. "/nodes/3/params/power"
  std::string message;  // what is wrong and what was expected
  DiagnosticKind kind = DiagnosticKind::Other;

  // "file:line:col: node 'id' at /nodes/3/params/power: message" (absent parts left out).
  std::string to_string() const;
};

// An InputError keeps at most this many problems and counts the rest: a hostile file can hold
// millions (a 64 MiB array of numbers where nodes belong), and nobody reads past the first few.
inline constexpr size_t kMaxDiagnostics = 1000;

// Thrown when input cannot be used. Carries every problem found, not just the first (up to
// kMaxDiagnostics; `omitted` counts those left out).
class InputError : public std::runtime_error {
 public:
  explicit InputError(std::vector<Diagnostic> diagnostics, size_t omitted = 0);
  const std::vector<Diagnostic>& diagnostics() const { return diagnostics_; }
  size_t omitted() const { return omitted_; }
  // Every kept diagnostic, one a line, and the count of the others.
  const char* what() const noexcept override { return message_.c_str(); }

 private:
  std::vector<Diagnostic> diagnostics_;
  size_t omitted_ = 0;
  std::string message_;
};

// Collects diagnostics while a pass runs (the first kMaxDiagnostics, then only a count); throws
// them all at once at the end.
// The same diagnostics with `file` on each that names none (the generator's passes know nodes,
// not files); the one place a command or the viewer adds the graph file to them.
std::vector<Diagnostic> with_file(std::vector<Diagnostic> diagnostics, const std::string& file);

class DiagnosticSink {
 public:
  void add(Diagnostic d) {
    if (items_.size() < kMaxDiagnostics) items_.push_back(std::move(d));
    else ++omitted_;
  }
  bool empty() const { return items_.empty(); }
  size_t size() const { return items_.size() + omitted_; }
  const std::vector<Diagnostic>& items() const { return items_; }
  size_t omitted() const { return omitted_; }
  void throw_if_any() const {
    if (!items_.empty()) throw InputError(items_, omitted_);
  }

 private:
  std::vector<Diagnostic> items_;
  size_t omitted_ = 0;
};

}  // namespace fx
