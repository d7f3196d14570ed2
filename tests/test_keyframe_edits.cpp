// SPDX-License-Identifier: MIT
// Keyframe edits as document commands (editor/model/keyframe_edits.h), no window: set, replace,
// delete and move keys, key the camera, timing; undo/redo; the graph stays valid and saves its tracks.
#include <gtest/gtest.h>

#include <filesystem>
#include <unistd.h>

#include "fx/graph_io.h"
#include "fx/graph_validation.h"
#include "model/editor_document.h"
#include "model/keyframe_edits.h"
#include "test_support.h"

namespace {

using namespace fx;
using namespace fx::editor;

const NodeLibrary& library() { return fx::test::builtin_library(); }

Graph mandelbulb() { return load_graph_file(FX_SOURCE_DIR "/graphs/examples/mandelbulb.json", library()); }

double number(const Value& v) { return std::get<double>(v); }

TEST(KeyframeEdits, FirstKeyCreatesTheAnimationAndTakesTheCurrentValue) {
  EditorDocument doc(library(), mandelbulb());
  ASSERT_FALSE(doc.graph().animation);
  Change c = doc.apply(set_key(doc.graph(), library(), "bulb", "power", 0.0));
  EXPECT_TRUE(has(c, Change::Params));
  EXPECT_FALSE(has(c, Change::Topology)) << "a key edit must not regenerate the shader";
  ASSERT_TRUE(doc.graph().animation);
  const Animation& a = *doc.graph().animation;
  EXPECT_EQ(a.duration, kDefaultDuration);
  EXPECT_EQ(a.fps, kDefaultFps);
  const AnimationTrack* t = find_track(doc.graph(), "bulb", "power");
  ASSERT_NE(t, nullptr);
  ASSERT_EQ(t->keys.size(), 1u);
  EXPECT_EQ(number(t->keys[0].value), 8.0);  // the example's power
  EXPECT_TRUE(doc.dirty());
  EXPECT_TRUE(validate_graph(doc.graph(), library()).empty());
  doc.undo();
  EXPECT_FALSE(doc.graph().animation);
  EXPECT_FALSE(doc.dirty());
  doc.redo();
  EXPECT_NE(find_track(doc.graph(), "bulb", "power"), nullptr);
}

TEST(KeyframeEdits, KeysInOrderReplaceAtTheSameFrameAndEvaluate) {
  EditorDocument doc(library(), mandelbulb());
  doc.apply(set_key(doc.graph(), library(), "bulb", "power", 2.0, 4.0));
  doc.apply(set_key(doc.graph(), library(), "bulb", "power", 0.0, 2.0));
  doc.apply(set_key(doc.graph(), library(), "bulb", "power", 6.0, 10.0));  // past the 4 s default
  const AnimationTrack* t = find_track(doc.graph(), "bulb", "power");
  ASSERT_EQ(t->keys.size(), 3u);
  EXPECT_EQ(t->keys[0].time, 0.0);
  EXPECT_EQ(t->keys[1].time, 2.0);
  EXPECT_EQ(t->keys[2].time, 6.0);
  EXPECT_EQ(doc.graph().animation->duration, 6.0) << "the duration grows to cover the key";
  // Within half a frame of a key is that key: replaced, its time kept.
  doc.apply(set_key(doc.graph(), library(), "bulb", "power", 2.0 + 0.4 / 30.0, 5.0));
  t = find_track(doc.graph(), "bulb", "power");
  ASSERT_EQ(t->keys.size(), 3u);
  EXPECT_EQ(t->keys[1].time, 2.0);
  EXPECT_EQ(number(t->keys[1].value), 5.0);
  const Node* bulb = doc.graph().find("bulb");
  const ParamDef* power = library().find("mandelbulb")->find_param("power");
  EXPECT_EQ(number(value_at(doc.graph(), *bulb, *power, 2.0)), 5.0);
  const double mid = number(value_at(doc.graph(), *bulb, *power, 1.0));
  EXPECT_GT(mid, 2.0);
  EXPECT_LT(mid, 5.0);
  // The static value is not the animated one.
  EXPECT_EQ(number(param_value(*bulb, *power)), 8.0);
  EXPECT_TRUE(validate_graph(doc.graph(), library()).empty());
}

TEST(KeyframeEdits, DeleteAndMoveKeepOrderAndUndo) {
  EditorDocument doc(library(), mandelbulb());
  for (double t : {0.0, 1.0, 2.0}) doc.apply(set_key(doc.graph(), library(), "bulb", "power", t, 3.0 + t));
  // Moving key 1 onto or past a neighbour is refused; the graph is unchanged.
  EXPECT_THROW(doc.apply(move_key(doc.graph(), "bulb", "power", 1, 2.0)), std::invalid_argument);
  EXPECT_THROW(doc.apply(move_key(doc.graph(), "bulb", "power", 1, 2.5)), std::invalid_argument);
  EXPECT_THROW(doc.apply(move_key(doc.graph(), "bulb", "power", 1, 0.0)), std::invalid_argument);
  EXPECT_EQ(find_track(doc.graph(), "bulb", "power")->keys[1].time, 1.0);
  // A drag is one undo step (merged moves).
  doc.seal();
  doc.apply(move_key(doc.graph(), "bulb", "power", 1, 1.2), true);
  doc.apply(move_key(doc.graph(), "bulb", "power", 1, 1.5), true);
  doc.seal();
  EXPECT_EQ(find_track(doc.graph(), "bulb", "power")->keys[1].time, 1.5);
  doc.undo();
  EXPECT_EQ(find_track(doc.graph(), "bulb", "power")->keys[1].time, 1.0);
  doc.redo();
  doc.apply(delete_key(doc.graph(), "bulb", "power", 0));
  ASSERT_EQ(find_track(doc.graph(), "bulb", "power")->keys.size(), 2u);
  EXPECT_EQ(find_track(doc.graph(), "bulb", "power")->keys[0].time, 1.5);
  doc.apply(delete_key(doc.graph(), "bulb", "power", 0));
  doc.apply(delete_key(doc.graph(), "bulb", "power", 0));
  EXPECT_EQ(find_track(doc.graph(), "bulb", "power"), nullptr) << "the track goes with its last key";
  EXPECT_THROW(doc.apply(delete_key(doc.graph(), "bulb", "power", 0)), std::invalid_argument);
  doc.undo();
  EXPECT_EQ(find_track(doc.graph(), "bulb", "power")->keys.size(), 1u);
}

TEST(KeyframeEdits, RefusesWhatValidationRefuses) {
  EditorDocument doc(library(), mandelbulb());
  EXPECT_THROW(set_key(doc.graph(), library(), "nope", "power", 0.0), std::invalid_argument);
  EXPECT_THROW(set_key(doc.graph(), library(), "bulb", "powr", 0.0), std::invalid_argument);
  EXPECT_THROW(set_key(doc.graph(), library(), "sun", "shadows", 0.0), std::invalid_argument);  // enum
  // Out of the param's range: the engine's validation names it; nothing changes.
  EXPECT_THROW(doc.apply(set_key(doc.graph(), library(), "bulb", "power", 0.0, 99.0)), std::invalid_argument);
  EXPECT_FALSE(doc.graph().animation);
  EXPECT_FALSE(doc.can_undo());
  // A duration shorter than the last key is refused.
  doc.apply(set_key(doc.graph(), library(), "bulb", "power", 3.0));
  EXPECT_THROW(doc.apply(set_timing(doc.graph(), 2.0, 30.0, false)), std::invalid_argument);
  EXPECT_THROW(doc.apply(set_timing(doc.graph(), 4.0, 0.0, false)), std::invalid_argument);
  doc.apply(set_timing(doc.graph(), 8.0, 24.0, true));
  EXPECT_EQ(doc.graph().animation->duration, 8.0);
  EXPECT_EQ(doc.graph().animation->fps, 24.0);
  EXPECT_TRUE(doc.graph().animation->loop);
}

TEST(KeyframeEdits, KeyCameraAndCameraAtTime) {
  EditorDocument doc(library(), mandelbulb());
  EXPECT_FALSE(camera_at(doc.graph(), library(), 0.0)) << "no camera track: the document's camera is the view";
  doc.apply(key_camera(doc.graph(), library(), 0.0, SetCamera{{0, 0, -3}, {0, 0, 0}}));
  doc.apply(key_camera(doc.graph(), library(), 2.0, SetCamera{{3, 0, 0}, {0, 1, 0}}));
  EXPECT_EQ(doc.undo_label(), "key camera at 2 s");
  for (const char* p : {"camera_position", "camera_target", "fov"}) {
    const AnimationTrack* t = find_track(doc.graph(), "render", p);
    ASSERT_NE(t, nullptr) << p;
    EXPECT_EQ(t->keys.size(), 2u) << p;
  }
  auto at2 = camera_at(doc.graph(), library(), 2.0);
  ASSERT_TRUE(at2);
  EXPECT_EQ(at2->position, (std::array<double, 3>{3, 0, 0}));
  EXPECT_EQ(at2->target, (std::array<double, 3>{0, 1, 0}));
  auto at1 = camera_at(doc.graph(), library(), 1.0);
  EXPECT_GT(at1->position[0], 0.0);
  EXPECT_LT(at1->position[0], 3.0);
  // One step each: undo removes the second camera key on all three tracks.
  doc.undo();
  EXPECT_EQ(find_track(doc.graph(), "render", "fov")->keys.size(), 1u);
  EXPECT_EQ(find_track(doc.graph(), "render", "camera_position")->keys.size(), 1u);
}

TEST(KeyframeEdits, SavedTracksLoadBack) {
  EditorDocument doc(library(), mandelbulb());
  doc.apply(set_key(doc.graph(), library(), "bulb", "power", 0.0, 2.0));
  doc.apply(set_key(doc.graph(), library(), "bulb", "power", 1.0, 11.0));
  doc.apply(set_interpolation(doc.graph(), "bulb", "power", 0, Interpolation::Ease));
  const auto path = std::filesystem::temp_directory_path() / ("fx_keyframes_" + std::to_string(::getpid()) + ".json");
  doc.save(path);
  Graph back = load_graph_file(path, library());
  std::filesystem::remove(path);
  const AnimationTrack* t = find_track(back, "bulb", "power");
  ASSERT_NE(t, nullptr);
  ASSERT_EQ(t->keys.size(), 2u);
  EXPECT_EQ(number(t->keys[1].value), 11.0);
  EXPECT_EQ(t->keys[0].interpolation, Interpolation::Ease);
}

}  // namespace

namespace {

TEST(KeyframeEdits, AColumnOfKeysMovesAndDeletesAsOneStep) {
  EditorDocument doc(library(), mandelbulb());
  doc.apply(key_camera(doc.graph(), library(), 0.0, SetCamera{{0, 0, -3}, {0, 0, 0}}));
  doc.apply(key_camera(doc.graph(), library(), 1.0, SetCamera{{3, 0, 0}, {0, 0, 0}}));
  auto column = keys_at(doc.graph(), "render", 1.0);
  ASSERT_EQ(column.size(), 3u);  // position, target, fov
  EXPECT_TRUE(keys_at(doc.graph(), "render", 0.5).empty());
  doc.apply(move_keys(doc.graph(), column, 2.0));
  for (const char* p : {"camera_position", "camera_target", "fov"})
    EXPECT_EQ(find_track(doc.graph(), "render", p)->keys[1].time, 2.0) << p;
  doc.apply(delete_keys(doc.graph(), keys_at(doc.graph(), "render", 0.0)));
  for (const char* p : {"camera_position", "camera_target", "fov"})
    EXPECT_EQ(find_track(doc.graph(), "render", p)->keys.size(), 1u) << p;
  doc.undo();
  doc.undo();
  for (const char* p : {"camera_position", "camera_target", "fov"})
    EXPECT_EQ(find_track(doc.graph(), "render", p)->keys[1].time, 1.0) << p;
}

}  // namespace

namespace {

TEST(KeyframeEdits, DeletingANodeDeletesItsTracks) {
  EditorDocument doc(library(), mandelbulb());
  doc.apply(AddNode{"sphere", {0, 0}, "ball"});
  doc.apply(set_key(doc.graph(), library(), "ball", "radius", 0.0, 0.5));
  doc.apply(set_key(doc.graph(), library(), "bulb", "power", 0.0, 3.0));
  doc.apply(DeleteNodes{{"ball"}});
  EXPECT_EQ(find_track(doc.graph(), "ball", "radius"), nullptr);
  EXPECT_NE(find_track(doc.graph(), "bulb", "power"), nullptr);
  EXPECT_TRUE(validate_graph(doc.graph(), library()).empty());
  doc.undo();
  EXPECT_NE(find_track(doc.graph(), "ball", "radius"), nullptr);
}

}  // namespace
