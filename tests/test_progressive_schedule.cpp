// The viewer's render budget without a window: what a still frame may spend, the moving scale,
// and the report the viewer test reads.
#include <gtest/gtest.h>

#include "model/progressive_schedule.h"

namespace {

using namespace fx::editor;

TEST(ProgressiveSchedule, StillBudgetIsWhatTheRestOfAThirtiethLeaves) {
  // The rest of the last frame (frame minus its render work) took 20 ms: 13 ms remain, capped at 12.
  EXPECT_DOUBLE_EQ(still_frame_budget(0.030, 0.010), kMaxFrameBudget);
  // 25 ms of UI and present leave 8.3 ms.
  EXPECT_NEAR(still_frame_budget(0.035, 0.010), 1.0 / 30.0 - 0.025, 1e-12);
  // A UI that misses 30 fps on its own: a fifth of its time, so accumulation never starves.
  EXPECT_NEAR(still_frame_budget(0.054, 0.004), 0.010, 1e-12);
  EXPECT_DOUBLE_EQ(still_frame_budget(0.200, 0.004), kMaxFrameBudget);
  // A 28 ms rest leaves 5.3 ms, less than its fifth (5.6 ms): the floor wins.
  EXPECT_NEAR(still_frame_budget(0.038, 0.010), 0.2 * 0.028, 1e-12);
}

TEST(ProgressiveSchedule, MovingScaleFitsThePassToTheFrame) {
  // A pass at scale 0.25 took a whole 30 fps frame with nothing else in it: it fits, the scale stays.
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
  EXPECT_NE(frames.report().find("still 40.0 (30 frames), moving 0.0 (0 frames), while a screenshot renders 20.0 (10 frames)"),
            std::string::npos)
      << frames.report();
}

}  // namespace
