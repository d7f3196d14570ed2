// SPDX-License-Identifier: MIT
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
  edited.find("sky")->params["top"] = std::vector<double>{0.1, 0.2, 0.3};           // unset before: set now
  edited.find("bulb")->params.erase("bailout");                                     // reset to its default
  edited.find("render")->params["camera_up"] = std::vector<double>{0.0, 0.0, 1.0};  // a roll: an ordinary param
  auto changed = fx::editor::changed_params(before, fx::editor::program_values(edited));
  ASSERT_TRUE(changed);
  EXPECT_EQ(*changed, (std::set<std::string>{"bulb.bailout", "bulb.power", "render.camera_up", "sky.top"}));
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

// Warm drag programs: made one by one once the graph is still and baked, for the hinted params
// (the selected node's sliders); the first edit of one takes its program, no compile, no wait.
TEST(DragSchedule, WarmProgramsAreMadeWhenStillAndServeTheFirstEditOfADrag) {
  BakeSchedule s = baked_at_power_8();
  EXPECT_FALSE(s.start(1.0)) << "no hints: nothing more to make";
  s.set_warm_hints({{"bulb.power"}, {"bulb.bailout"}});
  auto power = s.start(1.1);
  ASSERT_TRUE(power);
  EXPECT_TRUE(power->warm);
  EXPECT_EQ(power->live, std::set<std::string>{"bulb.power"});
  EXPECT_FALSE(s.start(1.2)) << "one program at a time";
  EXPECT_TRUE(s.warm_finished(power->ticket, true)) << "kept: made for these values";
  EXPECT_EQ(s.active(), Program::Baked) << "a warm program is not drawn";
  auto bailout = s.start(1.3);
  ASSERT_TRUE(bailout && bailout->warm);
  EXPECT_EQ(bailout->live, std::set<std::string>{"bulb.bailout"});
  EXPECT_TRUE(s.warm_finished(bailout->ticket, true));
  EXPECT_FALSE(s.start(1.4)) << "every hint served";
  // The first edit of a power drag: back from the baked program, and a warm one serves it.
  EXPECT_TRUE(s.params_changed(10.0, values(8.1)));
  ASSERT_EQ(s.last_edit(), std::set<std::string>{"bulb.power"});
  EXPECT_TRUE(s.has_warm({"bulb.power"}));
  EXPECT_FALSE(s.has_warm({"bulb.bailout"})) << "its power is baked at 8: the graph has left it";
  s.take_warm({"bulb.power"});
  EXPECT_EQ(s.active(), Program::Drag);
  EXPECT_EQ(s.active_live(), std::set<std::string>{"bulb.power"});
  EXPECT_FALSE(s.params_changed(10.05, values(8.2))) << "the drag's edits stay on it";
  EXPECT_FALSE(s.start(10.06)) << "no drag program to compile: the warm one has the power as a uniform";
  // Still again: the bake of power 8.2, then the bailout's program again (its constants moved);
  // the power's warm program still serves (only the power moved).
  auto bake = s.start(10.5);
  ASSERT_TRUE(bake && !bake->warm && bake->live.empty());
  EXPECT_TRUE(s.finished(bake->ticket, true));
  auto again = s.start(10.6);
  ASSERT_TRUE(again && again->warm);
  EXPECT_EQ(again->live, std::set<std::string>{"bulb.bailout"});
  EXPECT_EQ(s.counts().warm_started, 3);
  EXPECT_EQ(s.counts().warm_taken, 1);
  EXPECT_EQ(s.counts().drag_started, 0) << "the drag never waited for a compile";
}

TEST(DragSchedule, AWarmProgramTheGraphLeftIsDroppedAndAFailureStopsWarming) {
  BakeSchedule s = baked_at_power_8();
  s.set_warm_hints({{"bulb.power"}, {"bulb.bailout"}});
  auto power = s.start(1.1);
  ASSERT_TRUE(power);
  s.params_changed(2.0, values(8.0, 3.0));  // the bailout moved while the power's program compiled
  EXPECT_FALSE(s.warm_finished(power->ticket, true)) << "its bailout is baked at 2: stale";
  EXPECT_FALSE(s.has_warm({"bulb.power"}));
  auto bake = s.start(2.5);
  ASSERT_TRUE(bake && !bake->warm);
  EXPECT_TRUE(s.finished(bake->ticket, true));
  auto retry = s.start(2.6);
  ASSERT_TRUE(retry && retry->warm);
  EXPECT_FALSE(s.warm_finished(retry->ticket, false));
  EXPECT_FALSE(s.start(2.7)) << "a failed drag program ends warming until the topology changes";
  s.graph_changed(3.0, values(8.0, 3.0));
  auto rebake = s.start(3.5);
  ASSERT_TRUE(rebake);
  EXPECT_TRUE(s.finished(rebake->ticket, true));
  EXPECT_TRUE(s.start(3.6)) << "a new topology warms again";
}

TEST(DragSchedule, DragHintsAreTheSelectedNodesSliders) {
  fx::Graph g = fx::load_graph_file(std::filesystem::path(FX_SOURCE_DIR) / "graphs/examples/mandelbulb.json",
                                    fx::test::builtin_library());
  const auto& lib = fx::test::builtin_library();
  using Hints = std::vector<std::set<std::string>>;
  EXPECT_EQ(fx::editor::drag_hints(g, lib, {"bulb"}, 6),
            (Hints{{"bulb.power"}, {"bulb.iterations"}, {"bulb.bailout"}, {"bulb.trap_shape"}}))
      << "the trap enum is a combo, not a drag";
  EXPECT_EQ(fx::editor::drag_hints(g, lib, {"bulb"}, 2), (Hints{{"bulb.power"}, {"bulb.iterations"}}));
  EXPECT_TRUE(fx::editor::drag_hints(g, lib, {}, 6).empty());
  EXPECT_TRUE(fx::editor::drag_hints(g, lib, {"bulb", "sun"}, 6).empty()) << "the inspector shows one node";
  EXPECT_TRUE(fx::editor::drag_hints(g, lib, {"nosuchnode"}, 6).empty());
  // The moving camera is a uniform in every program: no drag program for it (camera_up is an
  // ordinary param and may have one).
  for (const auto& h : fx::editor::drag_hints(g, lib, {g.output}, 16)) {
    EXPECT_NE(*h.begin(), g.output + ".camera_position");
    EXPECT_NE(*h.begin(), g.output + ".camera_target");
  }
}

TEST(DragSchedule, EnumHintsAreTheSelectedNodesOtherComboOptions) {
  fx::Graph g = fx::load_graph_file(std::filesystem::path(FX_SOURCE_DIR) / "graphs/examples/mandelbulb.json",
                                    fx::test::builtin_library());
  const auto& lib = fx::test::builtin_library();
  auto options = [](const std::vector<fx::editor::EnumHint>& hints) {
    std::vector<std::string> out;
    for (const auto& h : hints) out.push_back(h.node + "." + h.param + "=" + std::get<std::string>(h.option));
    return out;
  };
  EXPECT_EQ(options(fx::editor::enum_hints(g, lib, {"bulb"}, 6)),
            (std::vector<std::string>{"bulb.trap=point", "bulb.trap=plane", "bulb.trap=shell"}))
      << "the current option (axes, the default) left out";
  g.find("bulb")->params["trap"] = std::string("plane");
  EXPECT_EQ(options(fx::editor::enum_hints(g, lib, {"bulb"}, 2)),
            (std::vector<std::string>{"bulb.trap=axes", "bulb.trap=point"}));
  EXPECT_TRUE(fx::editor::enum_hints(g, lib, {"bulb", "sun"}, 6).empty());
  EXPECT_EQ(options(fx::editor::enum_hints(g, lib, {"sun"}, 6)),
            (std::vector<std::string>{"sun.shadows=none", "sun.shadows=soft"}));
}

TEST(DragSchedule, SettledOnlyOnceBakedAndEveryWarmHintServed) {
  BakeSchedule s = baked_at_power_8();
  EXPECT_TRUE(s.settled(1.0));
  s.set_warm_hints({{"bulb.power"}});
  EXPECT_FALSE(s.settled(1.0)) << "a drag program to warm first";
  auto power = s.start(1.0);
  ASSERT_TRUE(power);
  EXPECT_FALSE(s.settled(1.1)) << "one in flight";
  ASSERT_TRUE(s.warm_finished(power->ticket, true));
  EXPECT_TRUE(s.settled(1.2));
  s.params_changed(2.0, values(8.0, 3.0));
  EXPECT_FALSE(s.settled(2.1)) << "an edit: the bake again first";
}

// An undo back to values baked before: the viewer finds their baked program in the renderer's
// cache and takes it at that edit (take_cached_bake); nothing is baked again, and a drag program
// still in flight cannot take its place.
TEST(DragSchedule, ACachedBakeTakenAtAnEditIsTheBakeOfItsValues) {
  BakeSchedule s = baked_at_power_8();
  const BakeSchedule::Request drag = drag_power(s);
  EXPECT_TRUE(s.dragging()) << "the second edit of the power continues a drag";
  ASSERT_FALSE(drag.live.empty());
  s.params_changed(10.2, values(8.0));  // the undo, 150 ms later: another set of edits...
  EXPECT_TRUE(s.dragging()) << "...of the same param, soon after: still a drag";
  s.params_changed(11.0, values(8.0, 3.0));
  EXPECT_FALSE(s.dragging()) << "another param: no drag";
  s.params_changed(11.6, values(8.0, 2.0));  // back to the values baked at open, a moment later
  EXPECT_FALSE(s.dragging());
  s.take_cached_bake();
  EXPECT_EQ(s.active(), Program::Baked);
  EXPECT_TRUE(s.active_live().empty());
  EXPECT_FALSE(s.finished(drag.ticket, true)) << "the drag program in flight is stale";
  EXPECT_EQ(s.active(), Program::Baked);
  EXPECT_FALSE(s.start(11.7)) << "not still yet, no drag: nothing to make";
  EXPECT_FALSE(s.start(12.1)) << "still: the cached bake is the bake of these values";
  EXPECT_EQ(s.counts().cached_bakes, 1);
  EXPECT_TRUE(s.params_changed(12.5, values(8.3))) << "an edit leaves it as it leaves any bake";
  EXPECT_EQ(s.active(), Program::Uniform);
}

}  // namespace
