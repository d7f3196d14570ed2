#pragma once
// Problems found in user input (graph files, node files), reported one line each.
#include <stdexcept>
#include <string>
#include <vector>

namespace fx {

struct Diagnostic {
  std::string file;     // the file the problem is in ("" when not from a file)
  int line = 0;         // 1-based line in that file, 0 when unknown
  int column = 0;       // 1-based column, 0 when unknown
  std::string node_id;  // the node concerned, "" when none
  std::string pointer;  // JSON pointer into the graph, e.g. "/nodes/3/params/power"
  std::string message;  // what is wrong and what was expected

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
