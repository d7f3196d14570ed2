// SPDX-License-Identifier: MIT
// How a pass is cut to a per-draw time budget (engine/src/gl/draw_scheduler.h), with the draw
// times given, not measured: the rules that the render tests used to check against the clock.
#include <gtest/gtest.h>

#include "gl/draw_scheduler.h"

namespace {

using fx::gl::DrawSizer;
using fx::gl::Tile;

Tile square(int side) { return {0, 0, side, side}; }

TEST(DrawSizer, ADrawOverTheBudgetHalvesTheSideUntilOneFits) {
  DrawSizer sizer(0.004, 256, 256, false);
  EXPECT_TRUE(sizer.record(square(256), 0.016));
  EXPECT_EQ(sizer.side(), 128);
  EXPECT_TRUE(sizer.record(square(128), 0.008));
  EXPECT_EQ(sizer.side(), 64);
  EXPECT_FALSE(sizer.record(square(64), 0.003)) << "a draw that fits keeps the side";
  EXPECT_EQ(sizer.side(), 64);
  EXPECT_EQ(sizer.stats().sides, (std::vector<int>{256, 128, 64})) << "every side used, the first included";
  EXPECT_DOUBLE_EQ(sizer.stats().slowest_at_final_side_seconds, 0.003)
      << "what was slow at the sides given up does not count against the final one";
  EXPECT_DOUBLE_EQ(sizer.stats().slowest_draw_seconds, 0.016);
  EXPECT_EQ(sizer.stats().draws, 3);
}

TEST(DrawSizer, TheSmallestSideIsTheFloor) {
  DrawSizer sizer(0.001, 2 * fx::kMinDrawSide, 256, false);
  sizer.record(square(2 * fx::kMinDrawSide), 1.0);
  EXPECT_EQ(sizer.side(), fx::kMinDrawSide);
  EXPECT_FALSE(sizer.record(square(fx::kMinDrawSide), 1.0)) << "nothing smaller to cut to";
  EXPECT_EQ(sizer.side(), fx::kMinDrawSide);
}

TEST(DrawSizer, OnlyAViewersSizerGrowsAndOnlyAfterACheapPass) {
  DrawSizer final_render(0.008, 64, 256, false), viewer(0.008, 64, 256, true);
  for (DrawSizer* s : {&final_render, &viewer}) {
    s->record(square(64), 0.0005);  // an eighth of the budget is 0.001
    s->pass_done();
  }
  EXPECT_EQ(final_render.side(), 64) << "a final render never grows back";
  EXPECT_EQ(viewer.side(), 128);
  viewer.record(square(128), 0.002);  // over an eighth: stays
  viewer.pass_done();
  EXPECT_EQ(viewer.side(), 128);
}

TEST(DrawSizer, WithoutABudgetNothingIsCut) {
  DrawSizer sizer(0.0, 256, 256, false);
  EXPECT_FALSE(sizer.record(square(256), 10.0));
  EXPECT_EQ(sizer.side(), 256);
  EXPECT_NEAR(sizer.predict(square(128)), 10.0 / 4, 1e-12) << "the cost per pixel of the draws so far";
}

}  // namespace
