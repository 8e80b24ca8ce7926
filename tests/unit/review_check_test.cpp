// The review check (track/review_check.h) on real frames of franck.mp4 with the real landmark
// model: the shape predictor in the box around the fit's face where the fit agrees, a full
// detection where it does not.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "candide/adapt/ibug68_start.h"
#include "candide/adapt/landmark_detector.h"
#include "candide/geometry/projection.h"
#include "candide/model/shape_basis.h"
#include "candide/track/frame_source.h"
#include "candide/track/review_check.h"
#include "test_support.h"

using namespace candide;

namespace {

cv::Mat franck_grey(int f) {
  cv::Mat bgr, grey;
  open_frame_source(std::string(CANDIDE_ASSETS_DIR) + "/media/franck.mp4")->read(f, bgr);
  cv::cvtColor(bgr, grey, cv::COLOR_BGR2GRAY);
  return grey;
}

// The fit the landmark start makes of frame f, as projected vertices, and the detection.
struct Fitted {
  Eigen::Matrix2Xd vertices;
  LandmarkDetection detection;
};
Fitted fitted(const cv::Mat& grey) {
  const auto d = shared_landmark_detector().detect(grey);
  EXPECT_TRUE(d.has_value());
  ShapeBasis basis(test::real_model(), default_animation_units());
  return {project_parameters(fit_ibug68(basis, d->points, false).b, basis), *d};
}

}  // namespace

TEST(ReviewCheck, AgreesWithAFullDetectionWhereTheFitIsRight) {
  for (int f : {0, 3000}) {
    const cv::Mat grey = franck_grey(f);
    const Fitted fit = fitted(grey);
    const auto d = review_frame(grey, fit.vertices);
    ASSERT_TRUE(d.has_value());
    EXPECT_LT(*d, kReviewFlag) << f;
    EXPECT_NEAR(*d, review_distance(fit.vertices, fit.detection.points), 0.01) << f;
  }
}

TEST(ReviewCheck, NeedsNoDetectionWhereTheFitAgrees) {
  // Frame 0 at 0.3 of its size (a 45-pixel face): too small for the HOG detector's window, so a
  // check that detected the face would have no opinion; the predictor placed around the fit
  // still finds the features, and agrees with the fit.
  const cv::Mat grey = franck_grey(0);
  const Fitted fit = fitted(grey);
  cv::Mat small;
  cv::resize(grey, small, cv::Size(), 0.3, 0.3, cv::INTER_AREA);
  ASSERT_FALSE(shared_landmark_detector().detect(small).has_value());
  // Pixel centres: x_small + 0.5 = 0.3 (x + 0.5).
  const Eigen::Matrix2Xd vertices = (0.3 * (fit.vertices.array() + 0.5) - 0.5).matrix();
  const auto d = review_frame(small, vertices);
  ASSERT_TRUE(d.has_value());
  EXPECT_LT(*d, kReviewFlag);
}

TEST(ReviewCheck, AFitHalfAFaceOffIsJudgedByADetection) {
  // Moved by half the outer-eye-corner distance, the fit drags the predictor's box with it
  // (the points in that box are about 0.2 off); the detection puts the face where it is.
  const cv::Mat grey = franck_grey(0);
  const Fitted fit = fitted(grey);
  Eigen::Matrix2Xd moved = fit.vertices;
  moved.row(0).array() += 0.5 * outer_eye_corner_distance(fit.detection.points);
  const auto d = review_frame(grey, moved);
  ASSERT_TRUE(d.has_value());
  EXPECT_GT(*d, kReviewLost);
}
