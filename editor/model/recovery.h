// SPDX-License-Identifier: MIT
#pragma once
// Autosave for crashes: while a document has unsaved changes the viewer writes it now and then to
// a recovery file of its own in the user's state folder (never beside the user's file). A save,
// a discard or a clean exit removes it, so a file whose process is gone is work a crash lost; the
// next start offers it.
#include <ctime>
#include <filesystem>
#include <string>
#include <vector>

namespace fx::editor {

// $XDG_STATE_HOME/fxplorer/recovery, else ~/.local/state/fxplorer/recovery; "" when neither is set.
std::filesystem::path recovery_dir();

struct Recovery {
  std::filesystem::path file;      // the recovery file itself
  std::filesystem::path document;  // the graph file the changes belong to ("" = untitled)
  std::string graph_text;          // the graph as saved JSON
  std::time_t saved_at = 0;
  long pid = 0;  // the process that wrote it
};

// This process's recovery file: `dir`/recovery-<pid>.json.
class RecoveryFile {
 public:
  explicit RecoveryFile(std::filesystem::path dir);
  // Atomic, so a crash mid-write leaves the previous autosave. Throws std::runtime_error.
  void write(const std::filesystem::path& document, const std::string& graph_text);
  void remove();
  bool written() const { return written_; }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path dir_, path_;
  bool written_ = false;
};

// Recovery files in `dir` left by processes that no longer run, newest first; unreadable files
// are skipped (and left alone).
std::vector<Recovery> orphaned_recoveries(const std::filesystem::path& dir);

// Removes the temporaries (.recovery-<pid>.json.tmp<pid>-<n>) of writers that no longer run: a
// crash between writing one and renaming it leaves it behind, and nothing else ever would.
// Returns how many went.
int remove_dead_temporaries(const std::filesystem::path& dir);

// "14:05 on 2026-12-14" (local time), for the recovery prompt.
std::string describe_time(std::time_t t);

}  // namespace fx::editor
