// SPDX-License-Identifier: MIT
#pragma once
// The problems panel: every current diagnostic (load, validation, glslang, GL driver, reload, node
// files), one line each; a click selects the node it names and focuses the param.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "fx/diagnostics.h"

namespace fx::viewer {

struct Problem {
  std::string source;  // "load", "graph", "glslang", "GL driver", "reload", "node files"
  Diagnostic diagnostic;
};

// The problems of each source are replaced together: a source that succeeds clears its own.
class ProblemList {
 public:
  void set(const std::string& source, const std::vector<Diagnostic>& diagnostics);
  void clear(const std::string& source) { set(source, {}); }
  const std::vector<Problem>& items() const { return items_; }
  bool empty() const { return items_.empty(); }
  // The first message for each node, for the canvas (red border, badge) and the inspector.
  std::map<std::string, std::string> by_node() const;

 private:
  std::vector<Problem> items_;
};

struct ProblemTarget {
  std::string node;
  std::string param;  // "" when the problem is not about one param
};

// The param a JSON pointer names: "/nodes/3/params/power" -> "power", else "".
std::string param_in_pointer(const std::string& pointer);

// Draws the list into the current window; returns what was clicked.
std::optional<ProblemTarget> draw_problems(const ProblemList& problems);

}  // namespace fx::viewer
