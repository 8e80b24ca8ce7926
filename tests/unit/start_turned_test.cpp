// The landmark start (make_track_start, the start of `track --detect`) on heads turned by a
// known yaw: `candide synth --truth-pose 0,±25` places the truth independently of any start
// (the photo's own fit only textures the mesh), frame 0 is rendered on the CPU, and the start
// reads it from dlib's points as a user's track does, without a trained model. The jaw contour
// is a silhouette: as the head turns it slides over the cheek while the mesh vertices it is
// mapped to turn with the head, so fitted with the other points it held the yaw toward frontal
// (before the start read the rotation without it: 8.0°, 13.7°, 13.8°, 8.7° off on the four
// frames below, mean 11.0°; after, 0.5–5.8°, mean 3.6°; with the pitch spread at 14°, 0.7–7.5°,
// mean 4.2°). The target is 2°: not met yet.
#include <gtest/gtest.h>

#include <numeric>

#include "rendered_start.h"
#include "test_support.h"

using namespace candide;

TEST(StartTurned, AHeadTurnedByAKnownYawIsReadTurned) {
  const std::vector<double> errors = test::start_rotation_errors(
      {{"franck_02045", "0,25"}, {"franck_02045", "0,-25"}, {"cage", "0,25"}, {"cage", "0,-25"}}, 1,
      test::temp_dir("start_turned"));
  ASSERT_EQ(errors.size(), 4u);
  for (double e : errors) EXPECT_LT(e, 9.0) << "the yaw held toward frontal";
  EXPECT_LT(std::accumulate(errors.begin(), errors.end(), 0.0) / errors.size(), 6.0)
      << "the mean yaw error of the four turned heads";
}
