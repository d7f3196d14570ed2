// SPDX-License-Identifier: MIT
// The autosave's timing (autosave_schedule.h).
#include "model/autosave_schedule.h"

namespace fx::editor {

bool AutosaveSchedule::due(double now, long revision, bool dirty) {
  if (!dirty) {  // saved, discarded or undone back to the file: nothing to recover
    seen_ = revision;
    written_ = -1;
    pending_ = false;
    return false;
  }
  if (revision != seen_) {
    seen_ = revision;
    last_change_ = now;
    if (!pending_) first_unwritten_ = now;
    pending_ = revision != written_;  // undo and redo back to what is on disk: nothing new
  }
  return pending_ && (now - last_change_ >= quiet_ || now - first_unwritten_ >= longest_);
}

void AutosaveSchedule::started(long revision) {
  written_ = revision;
  pending_ = false;
}

}  // namespace fx::editor
