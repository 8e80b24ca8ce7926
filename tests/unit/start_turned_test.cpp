// The landmark start (make_track_start, the start of `track --detect`) on heads turned by a
// known yaw: `candide synth --truth-pose 0,±25` places the truth independently of any start
// (the photo's own fit only textures the mesh), frame 0 is rendered on the CPU, and the start
// reads it from dlib's points as a user's track does, without a trained model. The jaw contour
// is a silhouette: as the head turns it slides over the cheek while the mesh vertices it is
// mapped to turn with the head, so fitted with the other points it held the yaw toward frontal
// (before the start read the rotation without it: 8.0°, 13.7°, 13.8°, 8.7° off on the four
// frames below, mean 11.0°; after, 0.5–5.8°, mean 3.6°). The target is 2°: not met yet.
#include <gtest/gtest.h>

#include <cmath>

#include "candide/eval/ground_truth_sequence.h"
#include "candide/track/frame_source.h"
#include "candide/track/model_source.h"
#include "candide/track/track_start.h"
#include "candide/track/tracking_models.h"
#include "test_support.h"

using namespace candide;

TEST(StartTurned, AHeadTurnedByAKnownYawIsReadTurned) {
  const std::string dir = test::temp_dir("start_turned");
  double error_sum = 0;
  int n = 0;
  for (const char* face : {"franck_02045", "cage"}) {
    const std::string photo = std::string(CANDIDE_ASSETS_DIR) + "/media/" + face + ".jpg";
    const std::string fit = dir + "/" + face + ".json";
    const auto made = test::run_candide("fit " + photo + " --detect -o " + fit);
    ASSERT_EQ(made.exit_code, 0) << made.err;
    for (const char* yaw : {"25", "-25"}) {
      SCOPED_TRACE(std::string(face) + " yaw " + yaw);
      const std::string seq = dir + "/" + face + "_" + yaw;
      const auto r = test::run_candide("synth --image " + photo + " --fit " + fit + " --truth-pose 0," + yaw +
                                       " --truth-shape 1 --frames 1 --renderer cpu -o " + seq);
      ASSERT_EQ(r.exit_code, 0) << r.err;
      const GroundTruthSequence truth = read_ground_truth_sequence(seq, test::real_model());
      const cv::Mat frame0 = read_image(seq + "/frames/000000.png");
      TrackingModels models(test::real_model(), TrackerSettings{});
      StartRequest request;
      request.review = false;
      const Eigen::VectorXd b = make_track_start(request, frame0, 0, models, ModelSource{}).b;
      const double error = std::abs(b[1] - truth.truth.rows[0].b[1]);
      std::printf("%s, true yaw %s°: read %.2f°, %.2f° off\n", face, yaw, b[1], error);
      EXPECT_LT(error, 9.0) << "the yaw held toward frontal";
      error_sum += error;
      ++n;
    }
  }
  EXPECT_LT(error_sum / n, 6.0) << "the mean yaw error of the four turned heads";
}
