// The landmark start (make_track_start, the start of `track --detect`) on heads tipped back by a
// known pitch: `candide synth --truth-pose -20,0` places the truth independently of any start
// (the photo's own fit only textures the mesh), frame 0 is rendered on the CPU, and the start
// reads it from dlib's points as a user's track does. With the pitch prior's spread at 7° about
// the upright view (chosen on calibration stills that are themselves seen from below, issue 23)
// these two heads read 12.1° and 11.9° off; at 14°, 7.5° and 7.2°. The target is 2°: not
// met yet.
#include <gtest/gtest.h>

#include <numeric>

#include "rendered_start.h"
#include "test_support.h"

using namespace candide;

TEST(StartPitched, AHeadTippedBackByAKnownPitchIsReadTippedBack) {
  const std::vector<double> errors =
      test::start_rotation_errors({{"audrey", "-20,0"}, {"SeanConnery", "-20,0"}}, 0, test::temp_dir("start_pitched"));
  ASSERT_EQ(errors.size(), 2u);
  for (double e : errors) EXPECT_LT(e, 9.0) << "the pitch held toward upright";
  EXPECT_LT(std::accumulate(errors.begin(), errors.end(), 0.0) / errors.size(), 8.0)
      << "the mean pitch error of the two tipped-back heads";
}
