// SPDX-License-Identifier: MIT
#pragma once
// The viewer's autosave: the document's state is handed over at each edit (a copy of the graph,
// made on the UI thread only when the revision changed), and a thread of its own writes the
// recovery file when AutosaveSchedule says so (1 s after the last edit, every 1.5 s during a run
// of edits), serialising and writing atomically (RecoveryFile::write) there. The UI thread never
// waits for the disk, and a slow frame does not delay the write: the thread keeps the time.
#include <condition_variable>
#include <filesystem>
#include <mutex>
#include <string>
#include <thread>

#include "fx/graph.h"
#include "model/autosave_schedule.h"
#include "model/recovery.h"

namespace fx::editor {

class Autosaver {
 public:
  Autosaver(RecoveryFile file, double quiet, double longest_wait);
  ~Autosaver();  // stops the thread; the file stays (a clean exit calls remove() first)
  Autosaver(const Autosaver&) = delete;
  Autosaver& operator=(const Autosaver&) = delete;

  // Each frame: the document's revision, whether it has unsaved changes, its file and graph
  // (copied only when the revision changed).
  void update(long revision, bool dirty, const std::filesystem::path& document, const Graph& graph);
  // The recovery file goes (after a save, a discard, a clean exit); a write in flight ends first
  // and none starts until the next edit.
  void remove();
  // Whether the file holds an autosave; the last write's error ("" when none), once.
  bool on_disk() const;
  std::string take_error();

 private:
  void run();
  double now() const;

  RecoveryFile file_;
  AutosaveSchedule schedule_;
  const std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  long revision_ = -1;
  bool dirty_ = false, writing_ = false, on_disk_ = false, stop_ = false;
  std::filesystem::path document_;
  Graph graph_;
  std::string error_;
  std::thread thread_;  // last: starts once the rest is made
};

}  // namespace fx::editor
