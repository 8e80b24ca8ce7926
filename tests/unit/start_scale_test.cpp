// The landmark start (make_track_start, the start of `track --detect`) reads the same pose from
// the same face at any image size: its priors on σ, the pitch and the AUs (adapt/ibug68_start.h)
// are weighed in units of the face's own scale, so a face of 60 px between the eyes and one of
// 240 px are pulled alike. A prior in plain pixels² would weigh 16 times more, against the
// points, on the smaller face and read it nearer upright. Real frames, dlib's points, the real
// model: franck.mp4 frame 0 (360×288) and the still franck_01829.jpg (720×576), each at half,
// its own and twice its size (dlib's points move by a fraction of a pixel between them, which
// moves the reading by up to 0.8°: tests/bench/start_terms on resized copies).
#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "candide/track/frame_source.h"
#include "candide/track/model_source.h"
#include "candide/track/track_start.h"
#include "candide/track/tracking_models.h"
#include "test_support.h"

using namespace candide;

namespace {

std::string media(const std::string& name) { return std::string(CANDIDE_ASSETS_DIR) + "/media/" + name; }

// The start's b on `bgr` resized by `factor`, as `track --detect --frames F:F+1` makes it
// without a trained model.
Eigen::VectorXd start_on(const cv::Mat& bgr, double factor) {
  cv::Mat scaled;
  cv::resize(bgr, scaled, cv::Size(), factor, factor, factor < 1 ? cv::INTER_AREA : cv::INTER_CUBIC);
  TrackingModels models(test::real_model(), TrackerSettings{});
  StartRequest request;
  request.review = false;
  return make_track_start(request, scaled, 0, models, ModelSource{}).b;
}

}  // namespace

TEST(StartScale, TheSameFaceResizedReadsTheSamePose) {
  cv::Mat frame0;
  ASSERT_TRUE(open_frame_source(media("franck.mp4"))->read(0, frame0));
  for (const auto& [name, image] : {std::pair{std::string("franck.mp4 frame 0"), frame0},
                                    std::pair{std::string("franck_01829.jpg"), read_image(media("franck_01829.jpg"))}}) {
    SCOPED_TRACE(name);
    const Eigen::VectorXd own = start_on(image, 1.0);
    for (double factor : {0.5, 2.0}) {
      SCOPED_TRACE(factor);
      const Eigen::VectorXd b = start_on(image, factor);
      EXPECT_NEAR(b[5] / own[5], factor, 0.03 * factor) << "the face's scale follows the image's";
      EXPECT_NEAR(b[0], own[0], 1.5) << "pitch";
      EXPECT_NEAR(b[1], own[1], 1.5) << "yaw";
    }
  }
}
