// Which fit a frame keeps when two runs cover it (track/better_fit.h): the lower error
// relative to each run's own lost threshold, never a lost fit over a tracked one.
#include <gtest/gtest.h>

#include "candide/track/better_fit.h"

namespace candide {
namespace {

FrameRecord fit(FrameStatus status, double error, double threshold) {
  FrameRecord r;
  r.status = status;
  r.error = error;
  r.lost_threshold = threshold;
  return r;
}

TEST(BetterFit, TheLowerRelativeErrorWinsAcrossRunsWithDifferentScales) {
  // Raw errors say the opposite: 300 > 150, but 300/1000 = 0.3 < 150/300 = 0.5.
  const FrameRecord forward = fit(FrameStatus::propagated, 300, 1000);
  const FrameRecord backward = fit(FrameStatus::propagated, 150, 300);
  EXPECT_TRUE(keeps_existing_fit(forward, backward));
  EXPECT_FALSE(keeps_existing_fit(backward, forward));
}

TEST(BetterFit, ALostFitNeverReplacesATrackedOne) {
  EXPECT_TRUE(keeps_existing_fit(fit(FrameStatus::propagated, 900, 1000), fit(FrameStatus::lost, 10, 1000)));
  EXPECT_TRUE(keeps_existing_fit(fit(FrameStatus::redetected, 900, 1000), fit(FrameStatus::lost, 2000, 1000)));
}

TEST(BetterFit, UnscoredOrUntrackedFramesAreReplaced) {
  const FrameRecord incoming = fit(FrameStatus::propagated, 500, 1000);
  EXPECT_FALSE(keeps_existing_fit(fit(FrameStatus::none, 1, 1000), incoming));
  EXPECT_FALSE(keeps_existing_fit(fit(FrameStatus::lost, 1, 1000), incoming));
  // An old project's fit has no threshold: its raw error compares with nothing.
  EXPECT_FALSE(keeps_existing_fit(fit(FrameStatus::propagated, 1, std::nan("")), incoming));
  // A new fit without a relative error loses to one that has it.
  EXPECT_TRUE(keeps_existing_fit(fit(FrameStatus::adapted, 500, 1000), fit(FrameStatus::propagated, 1, std::nan(""))));
}

TEST(BetterFit, AnEqualErrorTakesTheNewFit) {
  EXPECT_FALSE(keeps_existing_fit(fit(FrameStatus::propagated, 500, 1000), fit(FrameStatus::propagated, 50, 100)));
}

}  // namespace
}  // namespace candide
