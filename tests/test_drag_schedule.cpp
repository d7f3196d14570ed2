// The viewer's drag programs (issue 12) in the schedule, no GL (editor/model/bake_schedule.h):
// which params an edit changed, when a drag program is asked for, when it is swapped in and out,
// and the baked program once still. The viewer carrying it out is tests/test_editor_viewer.cpp
// (ReplayDragDrawsTheDragProgram...).
#include <gtest/gtest.h>

#include <filesystem>

#include "fx/graph_io.h"
#include "fx/group.h"
#include "model/bake_schedule.h"
#include "test_support.h"

namespace {

using fx::editor::BakeSchedule;
using fx::editor::ProgramValues;
using Program = BakeSchedule::Program;

ProgramValues values(double power, double bailout = 2.0, double scale = 1.0) {
  ProgramValues v;
  v.params["bulb.power"] = power;
  v.params["bulb.bailout"] = bailout;
  v.params["xf.scale"] = scale;
  return v;
}

// Open, still: the baked program of power 8 is active at t = 1.
BakeSchedule baked_at_power_8() {
  BakeSchedule s(0.4);
  s.graph_changed(0.0, values(8.0));
  auto bake = s.start(0.5);
  EXPECT_TRUE(bake && bake->live.empty());
  EXPECT_TRUE(s.finished(bake->ticket, true));
  EXPECT_EQ(s.active(), Program::Baked);
  return s;
}

// Two edits of the power 50 ms apart from t = 10 (a drag), and the drag program it asks for.
BakeSchedule::Request drag_power(BakeSchedule& s) {
  s.params_changed(10.0, values(8.1));
  s.params_changed(10.05, values(8.2));
  auto drag = s.start(10.06);
  EXPECT_TRUE(drag);
  return drag.value_or(BakeSchedule::Request{});
}

TEST(ProgramValues, AnEditNamesTheParamsItChangedAndAStructureChangeNone) {
  fx::Graph g = fx::load_graph_file(std::filesystem::path(FX_SOURCE_DIR) / "graphs/examples/mandelbulb.json",
                                    fx::test::builtin_library());
  const ProgramValues before = fx::editor::program_values(g);
  EXPECT_TRUE(before.params.count("bulb.power"));
  EXPECT_FALSE(before.params.count("render.camera_position")) << "the camera is a uniform of every program";
  fx::Graph edited = g;
  edited.find("bulb")->params["power"] = 7.5;
  edited.find("render")->params["camera_position"] = std::vector<double>{1.0, 2.0, 3.0};
  edited.find("sky")->params["top"] = std::vector<double>{0.1, 0.2, 0.3};  // unset before: set now
  edited.find("bulb")->params.erase("bailout");                            // reset to its default
  auto changed = fx::editor::changed_params(before, fx::editor::program_values(edited));
  ASSERT_TRUE(changed);
  EXPECT_EQ(*changed, (std::set<std::string>{"bulb.bailout", "bulb.power", "sky.top"}));
  EXPECT_EQ(fx::editor::changed_params(before, before), std::set<std::string>{});
  // A track more changes which params are uniforms in every program: beyond values.
  fx::Graph animated = g;
  animated.animation = fx::Animation{};
  animated.animation->tracks.push_back({"bulb", "power", {{0.0, 8.0}, {1.0, 9.0}}});
  EXPECT_FALSE(fx::editor::changed_params(before, fx::editor::program_values(animated)));
  // An edit inside a group makes a new group definition: beyond values.
  const fx::Graph grouped = fx::group_nodes(g, {"bulb"}, "grp", {});
  fx::Graph regrouped = fx::group_nodes(g, {"bulb"}, "grp", {});
  EXPECT_FALSE(fx::editor::changed_params(fx::editor::program_values(grouped), fx::editor::program_values(regrouped)));
}

TEST(DragSchedule, ADragGetsAProgramBakedButForTheDraggedParamAndStillTheBakedOne) {
  BakeSchedule s = baked_at_power_8();
  EXPECT_TRUE(s.params_changed(10.0, values(8.1))) << "the first edit of a drag: the uniform program at once";
  EXPECT_EQ(s.active(), Program::Uniform);
  EXPECT_FALSE(s.start(10.02)) << "one edit is a click: no compile for it";
  EXPECT_FALSE(s.params_changed(10.05, values(8.2))) << "already uniform";
  auto drag = s.start(10.06);
  ASSERT_TRUE(drag) << "the same param again: a drag, its program asked for at once";
  EXPECT_EQ(drag->live, std::set<std::string>{"bulb.power"});
  EXPECT_FALSE(s.start(10.07)) << "one program at a time";
  // The worker compiles while the drag goes on inside the set.
  for (int i = 0; i < 10; ++i) EXPECT_FALSE(s.params_changed(10.1 + 0.05 * i, values(8.3 + 0.1 * i)));
  EXPECT_TRUE(s.finished(drag->ticket, true)) << "the graph differs from it only in its uniform";
  EXPECT_EQ(s.active(), Program::Drag);
  EXPECT_EQ(s.active_live(), std::set<std::string>{"bulb.power"});
  EXPECT_FALSE(s.params_changed(10.7, values(9.5))) << "an edit inside the set stays on the drag program";
  EXPECT_EQ(s.active(), Program::Drag);
  EXPECT_FALSE(s.params_changed(10.75, values(9.6)));
  EXPECT_FALSE(s.start(10.8)) << "the drag program drawn serves the drag: nothing to start";
  auto bake = s.start(11.2);
  ASSERT_TRUE(bake) << "still for 0.4 s: the full bake";
  EXPECT_TRUE(bake->live.empty());
  EXPECT_TRUE(s.finished(bake->ticket, true));
  EXPECT_EQ(s.active(), Program::Baked);
  EXPECT_TRUE(s.active_live().empty());
  EXPECT_EQ(s.counts().drag_started, 1);
  EXPECT_EQ(s.counts().drag_swapped_in, 1);
  EXPECT_EQ(s.counts().swapped_in, 3);
  EXPECT_EQ(s.counts().back_to_uniform, 1) << "the drag program took the drag's edits";
}

TEST(DragSchedule, AnEditOutsideTheSetGoesBackToTheUniformProgramAtOnce) {
  BakeSchedule s = baked_at_power_8();
  const BakeSchedule::Request drag = drag_power(s);
  ASSERT_TRUE(s.finished(drag.ticket, true));
  EXPECT_TRUE(s.params_changed(10.2, values(8.2, 3.0))) << "bailout is baked in the drag program";
  EXPECT_EQ(s.active(), Program::Uniform);
  EXPECT_FALSE(s.start(10.25)) << "one bailout edit is no drag yet";
  s.params_changed(10.3, values(8.2, 3.5));
  auto bailout = s.start(10.31);
  ASSERT_TRUE(bailout);
  EXPECT_EQ(bailout->live, std::set<std::string>{"bulb.bailout"}) << "the new drag, power baked at 8.2";
  // The drag moves back to power while it compiles: its program bakes power, so it is stale.
  s.params_changed(10.4, values(8.3, 3.5));
  EXPECT_FALSE(s.finished(bailout->ticket, true));
  EXPECT_EQ(s.active(), Program::Uniform);
  EXPECT_EQ(s.counts().stale, 1);
}

TEST(DragSchedule, ClicksOnDifferentParamsStartNothingBeforeTheGraphIsStill) {
  BakeSchedule s = baked_at_power_8();
  s.params_changed(10.0, values(8.1));
  EXPECT_FALSE(s.start(10.1));
  s.params_changed(10.2, values(8.1, 2.5));
  EXPECT_FALSE(s.start(10.3));
  s.params_changed(10.35, values(8.1, 2.5, 1.2));
  EXPECT_FALSE(s.start(10.5));
  EXPECT_FALSE(s.params_changed(10.6, values(8.1, 2.5, 1.2))) << "the same values: nothing changed";
  auto bake = s.start(10.76);
  ASSERT_TRUE(bake) << "0.4 s after the last real edit";
  EXPECT_TRUE(bake->live.empty());
  EXPECT_EQ(s.counts().drag_started, 0);
}

TEST(DragSchedule, AStructureChangeDuringADragMakesItsProgramStale) {
  BakeSchedule s = baked_at_power_8();
  const BakeSchedule::Request drag = drag_power(s);
  ProgramValues animated = values(8.2);
  animated.animated.insert("bulb.power");
  EXPECT_FALSE(s.params_changed(10.1, animated)) << "uniform already";
  EXPECT_FALSE(s.finished(drag.ticket, true)) << "made for a graph without the track";
  EXPECT_FALSE(s.start(10.2)) << "no drag after a structure change until the same set moves twice";
}

TEST(DragSchedule, AFailedDragProgramIsNotAskedForAgainUntilTheTopologyChanges) {
  BakeSchedule s = baked_at_power_8();
  const BakeSchedule::Request drag = drag_power(s);
  EXPECT_FALSE(s.finished(drag.ticket, false));
  s.params_changed(10.1, values(8.3));
  s.params_changed(10.15, values(8.4));
  EXPECT_FALSE(s.start(10.16));
  EXPECT_TRUE(s.start(10.6)) << "the full bake is another program";
  EXPECT_EQ(s.counts().failed, 1);
}

}  // namespace
