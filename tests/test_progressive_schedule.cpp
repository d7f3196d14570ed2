// SPDX-License-Identifier: MIT
// The viewer's render budget without a window: what a still frame may spend, the moving scale,
// and the report the viewer test reads.
#include <gtest/gtest.h>

#include "model/progressive_schedule.h"

namespace {

using namespace fx::editor;

TEST(ProgressiveSchedule, StillBudgetIsWhatTheRestOfATargetFrameLeaves) {
  // The target frame is 1/36 s (27.8 ms), so that presented frames stay above 30 fps.
  ASSERT_NEAR(kTargetFrameSeconds, 1.0 / 36.0, 1e-15);
  // The rest of the last frame (frame minus its render work) took 10 ms: 17.8 ms remain, capped at 12.
  EXPECT_DOUBLE_EQ(still_frame_budget(0.020, 0.010), kMaxFrameBudget);
  // 20 ms of UI and present leave 7.8 ms.
  EXPECT_NEAR(still_frame_budget(0.030, 0.010), 1.0 / 36.0 - 0.020, 1e-12);
  // A UI that misses the target on its own: a fifth of its time, so accumulation never starves.
  EXPECT_NEAR(still_frame_budget(0.054, 0.004), 0.010, 1e-12);
  EXPECT_DOUBLE_EQ(still_frame_budget(0.200, 0.004), kMaxFrameBudget);
  // A 25 ms rest leaves 2.8 ms, less than its fifth (5 ms): the floor wins.
  EXPECT_NEAR(still_frame_budget(0.035, 0.010), 0.2 * 0.025, 1e-12);
}

TEST(ProgressiveSchedule, MovingScaleFitsThePassToTheFrame) {
  // A pass at scale 0.25 took a whole target frame with nothing else in it: it fits, the scale stays.
  const double frame = kTargetFrameSeconds;
  EXPECT_DOUBLE_EQ(adapted_moving_scale(0.25, frame, frame, frame), 0.25);
  // Four times over: half the side.
  EXPECT_DOUBLE_EQ(adapted_moving_scale(0.25, 4 * frame, 4 * frame, 4 * frame), 0.125);
  // The old 40 ms (25 fps) pass is now too slow: the scale shrinks.
  EXPECT_LT(adapted_moving_scale(0.25, 0.040, 0.040, 0.040), 0.25);
  // Never below 1/16 nor above 1/2.
  EXPECT_DOUBLE_EQ(adapted_moving_scale(0.25, 10.0, 10.0, 10.0), 1.0 / 16.0);
  EXPECT_DOUBLE_EQ(adapted_moving_scale(0.25, 0.0001, 0.0001, 0.0001), 0.5);
}

TEST(ProgressiveSchedule, StatsKeepTheWorstFrame) {
  ProgressiveStats stats;
  stats.record_still(0.003, 0.008);
  stats.record_still(0.011, 0.010);
  stats.record_still(0.002, 0.004);
  EXPECT_EQ(stats.still_frames, 3);
  EXPECT_DOUBLE_EQ(stats.max_still_work, 0.011);
  EXPECT_DOUBLE_EQ(stats.max_budget, 0.010);
  stats.full_samples = 2;
  stats.frames_to_first_full_sample = 40;
  const std::string line = stats.report(0.0025);
  EXPECT_NE(line.find("max work 11.00 ms, max budget 10.00 ms, slowest draw 2.50 ms"), std::string::npos) << line;
  EXPECT_NE(line.find("full-resolution samples 2, the first in 40 frames"), std::string::npos) << line;
}

TEST(ProgressiveSchedule, PresentedFramesPerKind) {
  PresentedFrames frames;
  for (int i = 0; i < 30; ++i) frames.add(PresentedFrames::Still, 0.025);
  for (int i = 0; i < 10; ++i) frames.add(PresentedFrames::Screenshot, 0.050);
  EXPECT_NEAR(frames.fps(PresentedFrames::Still), 40.0, 1e-9);
  EXPECT_NEAR(frames.fps(PresentedFrames::Screenshot), 20.0, 1e-9);
  EXPECT_EQ(frames.fps(PresentedFrames::Moving), 0.0);
  EXPECT_NE(frames.report().find(
                "still 40.0 (30 frames), moving 0.0 (0 frames), while a screenshot renders 20.0 (10 frames)"),
            std::string::npos)
      << frames.report();
}

}  // namespace

// The progressive display's state machine, driven frame by frame with a made-up clock.
TEST(ProgressiveState, MovingThenStillClimbsToFullResolutionAndStopsAtTheCap) {
  ProgressiveState state(4, 0.25);
  using Work = ProgressiveStep::Work;
  // Moving: every frame starts again, one whole pass at the moving scale; nothing to keep yet.
  ProgressiveStep s = state.plan({960, 540, true, false, false, 0.03, 10.0, 0});
  EXPECT_TRUE(s.restart);
  EXPECT_FALSE(s.keep_picture);
  EXPECT_DOUBLE_EQ(s.scale, 0.25);
  EXPECT_EQ(s.work, Work::WholePass);
  s = state.plan({960, 540, true, false, false, 0.03, 10.03, 1});
  EXPECT_TRUE(s.restart);
  EXPECT_FALSE(s.keep_picture) << "a whole pass ends this frame: nothing to keep";
  // Just stopped (within the settle time): still whole passes, no restart at the same scale.
  s = state.plan({960, 540, false, false, false, 0.03, 10.03 + ProgressiveState::kSettleSeconds / 2, 1});
  EXPECT_FALSE(s.restart);
  EXPECT_EQ(s.work, Work::None) << "the moving scale's cap is one pass";
  // Settled with a pass: doubling, keeping the picture while the first bigger pass is drawn in pieces.
  s = state.plan({960, 540, false, false, false, 0.03, 11.0, 1});
  EXPECT_TRUE(s.restart);
  EXPECT_TRUE(s.keep_picture);
  EXPECT_DOUBLE_EQ(s.scale, 0.5);
  EXPECT_EQ(s.work, Work::Budgeted);
  // No pass yet at 0.5: it stays there.
  s = state.plan({960, 540, false, false, false, 0.03, 11.1, 0});
  EXPECT_FALSE(s.restart);
  EXPECT_EQ(s.work, Work::Budgeted);
  s = state.plan({960, 540, false, false, false, 0.03, 11.2, 1});
  EXPECT_TRUE(s.restart);
  EXPECT_DOUBLE_EQ(s.scale, 1.0);
  EXPECT_EQ(state.sample_cap(), 4);
  s = state.plan({960, 540, false, false, false, 0.03, 11.3, 3});
  EXPECT_FALSE(s.restart);
  EXPECT_EQ(s.work, Work::Budgeted);
  EXPECT_FALSE(state.still_done(3));
  s = state.plan({960, 540, false, false, false, 0.03, 11.4, 4});
  EXPECT_EQ(s.work, Work::None);
  EXPECT_TRUE(state.still_done(4));
  // A new window size starts again at the same scale.
  s = state.plan({1920, 1080, false, false, false, 0.03, 11.5, 4});
  EXPECT_TRUE(s.restart);
  EXPECT_TRUE(s.keep_picture);
  EXPECT_EQ(state.target_width(), 1920);
}

TEST(ProgressiveState, AMenuOrAJobPausesTheWorkAndAMoveUnderAMenuKeepsThePicture) {
  ProgressiveState state(8, 0.25);
  using Work = ProgressiveStep::Work;
  state.plan({960, 540, false, false, false, 0.03, 5.0, 0});
  ProgressiveStep s = state.plan({960, 540, false, true, false, 0.03, 5.1, 2});
  EXPECT_EQ(s.work, Work::None);
  s = state.plan({960, 540, false, false, true, 0.03, 5.2, 2});
  EXPECT_EQ(s.work, Work::None) << "an F12 job has the budget";
  s = state.plan({960, 540, true, true, false, 0.03, 5.3, 2});
  EXPECT_TRUE(s.restart);
  EXPECT_TRUE(s.keep_picture) << "no pass will run under the menu: the old picture stays up";
  EXPECT_EQ(s.work, Work::None);
}

TEST(ProgressiveState, BudgetCountsTheLastFramesWorkAndTheMovingScaleAdapts) {
  ProgressiveState state(8, 0.0);
  state.plan({960, 540, false, false, false, 0.030, 1.0, 0});
  state.add_work(0.010);
  ProgressiveStep s = state.plan({960, 540, false, false, false, 0.035, 1.1, 0});
  EXPECT_NEAR(s.budget, still_frame_budget(0.035, 0.010), 1e-12);
  s = state.plan({960, 540, true, false, false, 0.030, 1.2, 0});
  EXPECT_DOUBLE_EQ(s.scale, 0.25);
  // A pass four times over its share shrinks the next moving scale.
  state.pass_done(0.100, 0.110);
  EXPECT_LT(state.moving_scale(), 0.25);
  EXPECT_DOUBLE_EQ(state.moving_scale(), adapted_moving_scale(0.25, 0.100, 0.110, 0.0));
}
