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

// Thrown when input cannot be used. Carries every problem found, not just the first.
class InputError : public std::runtime_error {
 public:
  explicit InputError(std::vector<Diagnostic> diagnostics);
  const std::vector<Diagnostic>& diagnostics() const { return diagnostics_; }

 private:
  std::vector<Diagnostic> diagnostics_;
};

// Collects diagnostics while a pass runs; throws them all at once at the end.
class DiagnosticSink {
 public:
  void add(Diagnostic d) { items_.push_back(std::move(d)); }
  bool empty() const { return items_.empty(); }
  size_t size() const { return items_.size(); }
  const std::vector<Diagnostic>& items() const { return items_; }
  void throw_if_any() const {
    if (!items_.empty()) throw InputError(items_);
  }

 private:
  std::vector<Diagnostic> items_;
};

}  // namespace fx
