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

#include <cmath>
#include <cstdio>
#include <string>

#include "rendered_start.h"
#include "test_support.h"

using namespace candide;

TEST(StartTurned, AHeadTurnedByAKnownYawIsReadTurned) {
  const std::string dir = test::temp_dir("start_turned");
  double error_sum = 0;
  int n = 0;
  for (const char* face : {"franck_02045", "cage"}) {
    for (const char* yaw : {"25", "-25"}) {
      SCOPED_TRACE(std::string(face) + " yaw " + yaw);
      const test::RenderedStart r = test::start_on_rendered_head(face, std::string("0,") + yaw, dir);
      ASSERT_EQ(r.error, "");
      const double error = std::abs(r.read[1] - r.truth[1]);
      std::printf("%s, true yaw %s°: read %.2f°, %.2f° off\n", face, yaw, r.read[1], error);
      EXPECT_LT(error, 9.0) << "the yaw held toward frontal";
      error_sum += error;
      ++n;
    }
  }
  EXPECT_LT(error_sum / n, 6.0) << "the mean yaw error of the four turned heads";
}
