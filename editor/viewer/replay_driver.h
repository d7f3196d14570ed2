#pragma once
// The replay driver: a replay file (editor/model/input_replay.h) fed to ImGui in place of GLFW's
// input, one step per frame; a held step (wait-file, sleep) repeats until its condition is met.
#include <chrono>
#include <filesystem>
#include <vector>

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
  // Mouse, buttons, wheel, keys, modifiers, typed text and the clipboard into ImGui's io (after
  // the GLFW backend's NewFrame, before ImGui::NewFrame).
  static void apply_input(const editor::ReplayFrame& step);
  // After the frame is presented: moves on unless the step is held. Returns whether it was held.
  bool end_frame();

 private:
  std::vector<editor::ReplayFrame> frames_;
  size_t at_ = 0;
  // When the current held step began (a plain flag + time: GCC 12 misreports an optional here).
  bool holding_ = false;
  std::chrono::steady_clock::time_point hold_since_{};
};

}  // namespace fx::viewer
