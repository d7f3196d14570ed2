// SPDX-License-Identifier: MIT
#pragma once
// The timeline (View > Timeline): play/pause, loop, the current frame and time, duration and fps,
// a scrub bar with the selected node's keys (click selects a column of keys, drag moves it in
// time, Delete removes it) and "Key camera". It owns the current time; edits leave as commands.
#include <optional>
#include <string>
#include <vector>

#include "fx/animation.h"
#include "model/editor_document.h"

namespace fx::viewer {

struct TimelineResult {
  std::vector<editor::Command> commands;
  bool merge = false;       // a key drag or a field drag in progress: one undo step
  bool seal = false;        // it ended
  bool key_camera = false;  // the viewer keys its live view (the panel does not know it)
  std::string message;      // a refused drag, for the status line
};

class TimelinePanel {
 public:
  double time() const { return time_; }
  bool playing() const { return playing_; }
  // The current time, clamped to the animation; the frame it shows is round(time * fps).
  void set_time(double seconds, const Animation& timing);
  void reset() { time_ = 0.0, playing_ = false, selected_.reset(); }
  // Play from here (from the start when at the end) or pause on the nearest frame.
  void toggle_playing(const Animation& timing);
  // While playing: the time moves on by `dt` (wrapping when looping, stopping at the end).
  // Returns whether it changed.
  bool advance(double dt, const Animation& timing);
  // Space (play/pause), Left/Right (a frame; Shift: to the start/end) when `keys_free`
  // (no text field, popup or canvas takes them). Returns whether the time changed.
  bool shortcuts(const Animation& timing, bool keys_free);
  // The panel's contents (inside the caller's window). `time_changed` is set when scrubbing.
  TimelineResult draw(const editor::EditorDocument& doc, bool& time_changed);

 private:
  double time_ = 0.0;
  bool playing_ = false;
  // The selected column of keys: all of one node's keys at one time.
  struct Column {
    std::string node;
    double time = 0.0;
  };
  std::optional<Column> selected_;
  bool dragging_key_ = false, scrubbing_ = false;
  float press_x_ = 0.0f;
};

}  // namespace fx::viewer
