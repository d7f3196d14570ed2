#include "fx/diagnostics.h"

namespace fx {

std::string Diagnostic::to_string() const {
  std::string out;
  if (!file.empty()) {
    out += file;
    if (line > 0) {
      out += ":" + std::to_string(line);
      if (column > 0) out += ":" + std::to_string(column);
    }
    out += ": ";
  }
  if (!node_id.empty()) out += "node '" + node_id + "'";
  if (!pointer.empty()) out += (node_id.empty() ? "at " : " at ") + pointer;
  if (!node_id.empty() || !pointer.empty()) out += ": ";
  out += message;
  return out;
}

InputError::InputError(std::vector<Diagnostic> diagnostics, size_t omitted)
    : std::runtime_error("invalid input"), diagnostics_(std::move(diagnostics)), omitted_(omitted) {
  if (diagnostics_.size() > kMaxDiagnostics) {
    omitted_ += diagnostics_.size() - kMaxDiagnostics;
    diagnostics_.resize(kMaxDiagnostics);
  }
  for (const auto& d : diagnostics_) {
    if (!message_.empty()) message_ += '\n';
    message_ += d.to_string();
  }
  if (omitted_ > 0) message_ += "\n... and " + std::to_string(omitted_) + " more problems";
}

}  // namespace fx
