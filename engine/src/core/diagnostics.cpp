// SPDX-License-Identifier: MIT
#include "fx/diagnostics.h"

namespace fx {

std::string_view diagnostic_kind_name(DiagnosticKind kind) {
  switch (kind) {
    case DiagnosticKind::Other: return "other";
    case DiagnosticKind::Io: return "io";
    case DiagnosticKind::Syntax: return "syntax";
    case DiagnosticKind::Structure: return "structure";
    case DiagnosticKind::BadId: return "bad_id";
    case DiagnosticKind::UnknownNodeType: return "unknown_node_type";
    case DiagnosticKind::UnknownParam: return "unknown_param";
    case DiagnosticKind::BadValue: return "bad_value";
    case DiagnosticKind::Range: return "range";
    case DiagnosticKind::BadLink: return "bad_link";
    case DiagnosticKind::TypeMismatch: return "type_mismatch";
    case DiagnosticKind::Cycle: return "cycle";
    case DiagnosticKind::MissingInput: return "missing_input";
    case DiagnosticKind::Output: return "output";
    case DiagnosticKind::NodeFile: return "node_file";
    case DiagnosticKind::Shader: return "shader";
    case DiagnosticKind::Option: return "option";
    case DiagnosticKind::Animation: return "animation";
  }
  return "other";
}

std::vector<Diagnostic> with_file(std::vector<Diagnostic> diagnostics, const std::string& file) {
  for (Diagnostic& d : diagnostics)
    if (d.file.empty()) d.file = file;
  return diagnostics;
}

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
