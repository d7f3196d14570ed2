// SPDX-License-Identifier: MIT
#pragma once
// The replay driver: a replay file (editor/model/input_replay.h) fed in place of GLFW's input, one
// step per frame; a held step (wait-file, sleep) repeats until its condition is met. Each step
// becomes the events that turn the last step's state into its own (modifiers first, then the
// cursor, buttons, keys, wheel, characters), plus its taps and typing, pushed into the input
// queue that the window's events go to, so replays go through the same queue as a user's keys.
#include <chrono>
#include <filesystem>
#include <vector>

#include "model/input_queue.h"
#include "model/input_replay.h"

namespace fx::viewer {

class ReplayDriver {
 public:
  // Throws InputError (exit code 2) naming the file on a missing or malformed replay.
  void load(const std::filesystem::path& file);
  bool empty() const { return frames_.empty(); }
  size_t size() const { return frames_.size(); }
  bool done() const { return at_ >= frames_.size(); }
  // This frame's step, null once the replay is over.
  const editor::ReplayFrame* step() const { return done() ? nullptr : &frames_[at_]; }
  // The step's input events into `queue` (once per step, a held step's only on its first frame)
  // and its clipboard into ImGui.
  void push_input(const editor::ReplayFrame& step, editor::InputQueue& queue);
  // A replay key name as a GLFW key code (-1: unknown).
  static int key_code(const std::string& name);
  // After the frame is presented: moves on unless the step is held. Returns whether it was held.
  bool end_frame();

 private:
  std::vector<editor::ReplayFrame> frames_;
  size_t at_ = 0;
  size_t pushed_ = 0;         // steps whose events are queued
  editor::ReplayFrame last_;  // the state the queued events lead to
  // When the current held step began (a plain flag + time: GCC 12 misreports an optional here).
  bool holding_ = false;
  std::chrono::steady_clock::time_point hold_since_{};
};

}  // namespace fx::viewer
