// SPDX-License-Identifier: MIT
#pragma once
// When the viewer writes its recovery file (editor/model/recovery.h): once the document has been
// still for `quiet` seconds after an edit, and during a run of edits (a slider dragged on and
// on) as soon as the oldest edit not on disk is `longest_wait` seconds old, so no edit is more
// than about two seconds from the disk (the write itself runs off the UI thread). No clock here:
// the caller passes the time, so tests step it.
namespace fx::editor {

class AutosaveSchedule {
 public:
  explicit AutosaveSchedule(double quiet = 1.0, double longest_wait = 1.5) : quiet_(quiet), longest_(longest_wait) {}
  // Each frame: the document's revision and whether it has unsaved changes. True when the
  // recovery file should be written now (then call started()).
  bool due(double now, long revision, bool dirty);
  // A write of `revision` has started.
  void started(long revision);
  // Whether an edit waits to be written.
  bool pending() const { return pending_; }

 private:
  double quiet_, longest_;
  long seen_ = -1, written_ = -1;
  double last_change_ = 0, first_unwritten_ = 0;
  bool pending_ = false;
};

}  // namespace fx::editor
