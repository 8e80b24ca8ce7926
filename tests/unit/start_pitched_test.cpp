// The landmark start (make_track_start, the start of `track --detect`) on heads tipped back by a
// known pitch: `candide synth --truth-pose -20,0` places the truth independently of any start
// (the photo's own fit only textures the mesh), frame 0 is rendered on the CPU, and the start
// reads it from dlib's points as a user's track does. With a pitch prior of 7° about the upright
// view (chosen on calibration stills that are themselves seen from below, issue 23) these two
// heads read 12.1° and 11.9° off; without it 4.7° and 5.5° (the independent-truth sequences of
// tests/bench/independent_truth_starts.py). The target is 2°: not met yet.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "rendered_start.h"
#include "test_support.h"

using namespace candide;

TEST(StartPitched, AHeadTippedBackByAKnownPitchIsReadTippedBack) {
  const std::string dir = test::temp_dir("start_pitched");
  double error_sum = 0;
  int n = 0;
  for (const char* face : {"audrey", "SeanConnery"}) {
    SCOPED_TRACE(face);
    const test::RenderedStart r = test::start_on_rendered_head(face, "-20,0", dir);
    ASSERT_EQ(r.error, "");
    const double error = std::abs(r.read[0] - r.truth[0]);
    std::printf("%s, true pitch %.1f°: read %.2f°, %.2f° off\n", face, r.truth[0], r.read[0], error);
    EXPECT_LT(error, 9.0) << "the pitch held toward upright";
    error_sum += error;
    ++n;
  }
  EXPECT_LT(error_sum / n, 8.0) << "the mean pitch error of the two tipped-back heads";
}
