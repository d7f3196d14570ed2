// SPDX-License-Identifier: MIT
// The viewer's input queue, key routing and autosave timing without a window: a tap of any
// length is seen exactly once, typed text keeps its order and its newlines, keys go where they
// were pressed, and the recovery file is due within two seconds of an edit.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <string>

#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <thread>

#include "model/autosave_schedule.h"
#include "model/autosaver.h"
#include "model/input_queue.h"
#include "model/key_routing.h"

namespace {

using fx::editor::AutosaveSchedule;
using fx::editor::InputEvent;
using fx::editor::InputFrame;
using fx::editor::InputQueue;
using fx::editor::KeyKind;
using fx::editor::KeyOwners;
using fx::editor::KeyTarget;
using fx::editor::RoutingState;

// GLFW's codes, written out: the model does not include GLFW.
constexpr int kA = 65, kS = 83, kF = 70, kEnter = 257, kDelete = 261, kBackspace = 259, kCtrl = 341, kShift = 340;

void tap(InputQueue& q, int key, KeyKind kind = KeyKind::Other) {
  q.push(InputEvent::key(key, true, kind));
  q.push(InputEvent::key(key, false, kind));
}

// Typing as GLFW delivers it: each letter's press, its character, its release; '\n' is Enter.
void type(InputQueue& q, const std::string& text) {
  for (char c : text) {
    if (c == '\n') {
      tap(q, kEnter);
      continue;
    }
    const int key = 'A' + (c - 'a');
    q.push(InputEvent::key(key, true, KeyKind::Text));
    q.push(InputEvent::character(static_cast<unsigned char>(c)));
    q.push(InputEvent::key(key, false, KeyKind::Text));
  }
}

// What ImGui 1.86's multiline text field makes of a frame: the frame's characters first, then a
// newline for an Enter pressed in it.
std::string field_after(InputQueue& q, int max_frames = 100) {
  std::string text;
  for (int f = 0; f < max_frames && q.pending() > 0; ++f) {
    const InputFrame frame = q.take_frame();
    for (unsigned c : frame.chars) text += static_cast<char>(c);
    for (int k : frame.pressed)
      if (k == kEnter) text += '\n';
  }
  return text;
}

TEST(InputQueue, TapBetweenTwoFramesIsDownOnOneAndUpOnTheNext) {
  InputQueue q;
  tap(q, kDelete);
  const InputFrame first = q.take_frame();
  ASSERT_EQ(first.pressed.size(), 1u);
  EXPECT_EQ(first.pressed[0], kDelete);
  EXPECT_TRUE(q.key_down(kDelete)) << "the press is seen for a whole frame";
  const InputFrame second = q.take_frame();
  EXPECT_TRUE(second.pressed.empty());
  ASSERT_EQ(second.released.size(), 1u);
  EXPECT_FALSE(q.key_down(kDelete));
  EXPECT_EQ(q.pending(), 0u);
}

TEST(InputQueue, EveryTapOfARunIsSeen) {
  InputQueue q;
  for (int i = 0; i < 8; ++i) tap(q, 'V', KeyKind::Text);
  int presses = 0, frames = 0;
  while (q.pending() > 0 && frames < 100) {
    presses += static_cast<int>(q.take_frame().pressed.size());
    ++frames;
  }
  EXPECT_EQ(presses, 8);
  EXPECT_EQ(frames, 16) << "one transition per key per frame";
}

TEST(InputQueue, CtrlSTappedAtOnceHasCtrlDownWithTheS) {
  InputQueue q;
  q.push(InputEvent::key(kCtrl, true, KeyKind::Modifier));
  tap(q, kS, KeyKind::Text);
  q.push(InputEvent::key(kCtrl, false, KeyKind::Modifier));
  const InputFrame first = q.take_frame();
  ASSERT_EQ(first.pressed.size(), 1u);
  EXPECT_EQ(first.pressed[0], kS);
  EXPECT_TRUE(q.key_down(kCtrl));
  q.take_frame();
  EXPECT_FALSE(q.key_down(kS));
  q.take_frame();
  EXPECT_FALSE(q.key_down(kCtrl));
}

TEST(InputQueue, AModifierAfterAKeyWaitsForTheNextFrame) {
  InputQueue q;
  q.push(InputEvent::key(kS, true, KeyKind::Text));
  q.push(InputEvent::key(kCtrl, true, KeyKind::Modifier));
  q.take_frame();
  EXPECT_TRUE(q.key_down(kS));
  EXPECT_FALSE(q.key_down(kCtrl)) << "S then Ctrl is not Ctrl+S";
}

TEST(InputQueue, TypedTextWithNewlinesArrivesWholeAndInOrder) {
  InputQueue q;
  type(q, "abc\ndef\n\nghi");
  EXPECT_EQ(field_after(q), "abc\ndef\n\nghi");
}

TEST(InputQueue, ACharacterNeverFollowsAnEditingKeyInOneFrame) {
  InputQueue q;
  type(q, "ab");
  tap(q, kBackspace);
  type(q, "c\nd");
  for (int f = 0; f < 100 && q.pending() > 0; ++f) {
    const InputFrame frame = q.take_frame();
    for (int k : frame.pressed)
      if (k == kEnter || k == kBackspace) {
        EXPECT_TRUE(frame.chars.empty()) << "frame " << f;
      }
  }
}

TEST(InputQueue, CapitalsComeWithShiftHeld) {
  InputQueue q;
  q.push(InputEvent::key(kShift, true, KeyKind::Modifier));
  q.push(InputEvent::key(kA, true, KeyKind::Text));
  q.push(InputEvent::character('A'));
  q.push(InputEvent::key(kA, false, KeyKind::Text));
  q.push(InputEvent::key(kShift, false, KeyKind::Modifier));
  const InputFrame first = q.take_frame();
  EXPECT_TRUE(q.key_down(kShift));
  ASSERT_EQ(first.chars.size(), 1u) << "a printable key's press and its character share a frame";
  EXPECT_EQ(first.chars[0], unsigned('A'));
}

TEST(InputQueue, AClickBetweenTwoFramesIsSeenWhereItHappened) {
  InputQueue q;
  q.push(InputEvent::move(10, 20));
  q.push(InputEvent::button(0, true));
  q.push(InputEvent::button(0, false));
  q.push(InputEvent::move(300, 400));
  q.take_frame();
  EXPECT_TRUE(q.button_down(0));
  EXPECT_EQ(q.cursor_x(), 10);
  EXPECT_EQ(q.cursor_y(), 20);
  q.take_frame();
  EXPECT_FALSE(q.button_down(0));
  EXPECT_EQ(q.cursor_x(), 10) << "the release too, before the cursor moves on";
  q.take_frame();
  EXPECT_EQ(q.cursor_x(), 300);
}

TEST(InputQueue, AKeyIsPressedWhereTheCursorIs) {
  InputQueue q;
  q.push(InputEvent::move(5, 5));
  q.push(InputEvent::key(kF, true, KeyKind::Text));
  q.push(InputEvent::move(900, 5));
  q.take_frame();
  EXPECT_TRUE(q.key_down(kF));
  EXPECT_EQ(q.cursor_x(), 5) << "the cursor move after the press waits, so F goes where it was pressed";
}

TEST(InputQueue, TypingIsSeenWhereItWasTyped) {
  InputQueue q;
  q.push(InputEvent::move(800, 230));  // over the code editor
  type(q, "x");
  q.push(InputEvent::move(450, 150));  // then over the picture
  tap(q, kF, KeyKind::Text);
  const InputFrame first = q.take_frame();
  ASSERT_EQ(first.chars.size(), 1u);
  EXPECT_EQ(q.cursor_x(), 800) << "the x goes to the field under the mouse, not to where F is pressed";
  q.take_frame();  // X's release, the move, F's press
  EXPECT_TRUE(q.key_down(kF));
  EXPECT_EQ(q.cursor_x(), 450);
}

TEST(InputQueue, WheelNotchesAddUpAndRepeatsAreNoOps) {
  InputQueue q;
  q.push(InputEvent::scroll(0, 1));
  q.push(InputEvent::scroll(0, 2));
  q.push(InputEvent::key(kA, false, KeyKind::Text));  // a release of a key that is up
  const InputFrame f = q.take_frame();
  EXPECT_EQ(f.wheel_y, 3);
  EXPECT_TRUE(f.released.empty());
  EXPECT_EQ(q.pending(), 0u);
}

TEST(KeyRouting, PopupsThenTextFieldsThenTheMouse) {
  RoutingState s;
  s.hovered = KeyTarget::Canvas;
  EXPECT_EQ(route_keys(s), KeyTarget::Canvas);
  s.text_field_active = true;
  EXPECT_EQ(route_keys(s), KeyTarget::TextField) << "a one-line field keeps the keys wherever the mouse is";
  s.popup_open = true;
  EXPECT_EQ(route_keys(s), KeyTarget::Popup);
}

TEST(KeyRouting, TheCodeEditorTypesOnlyWithTheMouseOverTheInspector) {
  RoutingState s;
  s.text_field_active = s.code_editor_active = true;
  s.hovered = KeyTarget::Inspector;
  EXPECT_EQ(route_keys(s), KeyTarget::TextField);
  EXPECT_FALSE(key_ends_text_edit(s));
  s.hovered = KeyTarget::Picture;  // F over the picture frames; it types no "f"
  EXPECT_EQ(route_keys(s), KeyTarget::Picture);
  EXPECT_TRUE(key_ends_text_edit(s));
}

TEST(KeyRouting, AKeyBelongsToWhereItWasPressedUntilReleased) {
  InputQueue q;
  KeyOwners owners;
  const int kD = 'D';
  q.push(InputEvent::key(kD, true, KeyKind::Text));  // D answers the close prompt
  owners.update(q.take_frame(), KeyTarget::Popup);
  owners.update(q.take_frame(), KeyTarget::Picture);  // the prompt has closed; D is still held
  EXPECT_FALSE(owners.held_for(q, kD, KeyTarget::Picture)) << "the prompt's D does not fly the camera";
  q.push(InputEvent::key(kD, false, KeyKind::Text));
  q.push(InputEvent::key(kD, true, KeyKind::Text));
  owners.update(q.take_frame(), KeyTarget::Picture);
  owners.update(q.take_frame(), KeyTarget::Picture);
  EXPECT_TRUE(owners.held_for(q, kD, KeyTarget::Picture)) << "pressed again over the picture: it flies";
}

TEST(AutosaveSchedule, OneSecondAfterTheLastEdit) {
  AutosaveSchedule s(1.0, 1.5);
  EXPECT_FALSE(s.due(0.0, 1, false));
  EXPECT_FALSE(s.due(10.0, 2, true));  // an edit at 10 s
  EXPECT_FALSE(s.due(10.9, 2, true));
  EXPECT_TRUE(s.due(11.0, 2, true));
  s.started(2);
  EXPECT_FALSE(s.due(12.0, 2, true)) << "written: nothing new";
  EXPECT_FALSE(s.due(30.0, 1, false)) << "saved";
}

TEST(AutosaveSchedule, ARunOfEditsIsWrittenEveryOneAndAHalfSeconds) {
  AutosaveSchedule s(1.0, 1.5);
  double written_at = -1;
  double first_unwritten = 0;
  long revision = 1;
  double worst = 0;
  for (double t = 0.0; t < 10.0; t += 0.05) {  // a slider dragged for 10 s at 20 fps
    ++revision;
    if (s.due(t, revision, true)) {
      s.started(revision);
      written_at = t;
      worst = std::max(worst, t - first_unwritten);
      first_unwritten = t + 0.05;
    }
  }
  EXPECT_GE(written_at, 8.0);
  EXPECT_LE(worst, 1.55) << "no edit waits more than 1.5 s (plus a frame) for the disk";
}

TEST(AutosaveSchedule, UndoBackToWhatIsOnDiskWritesNothing) {
  AutosaveSchedule s(1.0, 1.5);
  s.due(0.0, 5, true);
  ASSERT_TRUE(s.due(1.0, 5, true));
  s.started(5);
  s.due(2.0, 6, true);
  EXPECT_TRUE(s.pending());
  s.due(2.1, 5, true);
  EXPECT_FALSE(s.pending());
}

// The thread writes the recovery file on its own, without the caller calling again: a slow
// frame does not delay it. remove() takes it away and nothing is written until the next edit.
TEST(Autosaver, WritesOnItsThreadAfterTheQuietTimeAndRemoves) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("fx_autosaver_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fx::editor::RecoveryFile file(dir);
  const fs::path path = file.path();
  fx::editor::Autosaver saver(file, 0.3, 0.45);
  fx::Graph graph;
  graph.title = "autosaved";
  saver.update(1, false, "", graph);
  saver.update(2, true, dir / "g.json", graph);
  const auto t0 = std::chrono::steady_clock::now();
  while (!saver.on_disk() && std::chrono::steady_clock::now() - t0 < std::chrono::seconds(5))
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_TRUE(saver.on_disk());
  EXPECT_GE(took, 0.25) << "not before the quiet time";
  EXPECT_LT(took, 1.5);
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_NE(text.str().find("autosaved"), std::string::npos) << text.str();
  saver.remove();
  EXPECT_FALSE(fs::exists(path));
  std::this_thread::sleep_for(std::chrono::milliseconds(600));
  EXPECT_FALSE(fs::exists(path)) << "nothing new to write after remove()";
  EXPECT_EQ(saver.take_error(), "");
  fs::remove_all(dir);
}

}  // namespace
