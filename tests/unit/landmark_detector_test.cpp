// dlib's landmark detector on real frames, the start fit it gives, the review distance and
// the runaway check: the real model file from libdlib-data, franck.mp4, no stand-ins.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "candide/adapt/detected_start.h"
#include "candide/adapt/ibug68_start.h"
#include "candide/adapt/landmark_detector.h"
#include "candide/geometry/projection.h"
#include "candide/model/ibug68_mapping.h"
#include "candide/model/shape_basis.h"
#include "test_support.h"
#include "candide/track/frame_checks.h"
#include "candide/track/frame_source.h"
#include "candide/track/review_check.h"
#include "candide/util/input_error.h"

using namespace candide;

namespace {

std::string media(const std::string& name) { return std::string(CANDIDE_ASSETS_DIR) + "/media/" + name; }

cv::Mat franck_frame(int f) {
  cv::Mat m;
  open_frame_source(media("franck.mp4"))->read(f, m);
  return m;
}

Eigen::Vector2d mean_of(const Eigen::Matrix2Xd& p, int first, int last) {
  return p.middleCols(first, last - first + 1).rowwise().mean();
}

}  // namespace

TEST(LandmarkDetector, FindsFranckFrame0sEyesWhereAPersonPutThem) {
  const cv::Mat frame = franck_frame(0);
  ASSERT_FALSE(frame.empty());
  std::string why;
  const auto d = shared_landmark_detector().detect(frame, &why);
  ASSERT_TRUE(d.has_value()) << why;
  ASSERT_EQ(d->points.cols(), 68);
  // The pupils judged by eye on a 5× enlargement of frame 0: (167, 127) and (222, 120) — the
  // head is rolled, the image-left eye lower (the upright Haar start missed this). The iBUG
  // eye rings' centres must be within a few pixels, and the eye line must tilt the same way.
  const Eigen::Vector2d right = mean_of(d->points, 36, 41), left = mean_of(d->points, 42, 47);
  EXPECT_LT((right - Eigen::Vector2d(167, 127)).norm(), 5.0) << right.transpose();
  EXPECT_LT((left - Eigen::Vector2d(222, 120)).norm(), 5.0) << left.transpose();
  EXPECT_GT(right.y() - left.y(), 3.0);
  const double eyes = outer_eye_corner_distance(d->points);
  EXPECT_GT(eyes, 70);
  EXPECT_LT(eyes, 110);
}

TEST(LandmarkDetector, FitOfThe68PointsLiesOnThem) {
  const cv::Mat frame = franck_frame(0);
  const auto d = shared_landmark_detector().detect(frame);
  ASSERT_TRUE(d.has_value());
  ShapeBasis basis(test::real_model(), default_animation_units());
  const LandmarkFitResult r = fit_ibug68(basis, d->points, /*solve_shape=*/true);
  basis.set_shape_parameters(r.sigma);  // the start fits the person's σ too
  const Eigen::Matrix2Xd vertices = project_parameters(r.b, basis);
  // The fitted mesh at the eye corners and the nose base: within 8 % of the eye distance.
  const Eigen::Matrix2Xd mapped = ibug68_from_vertices(vertices);
  const double unit = outer_eye_corner_distance(d->points);
  for (int k : {36, 39, 42, 45, 30, 33}) EXPECT_LT((mapped.col(k) - d->points.col(k)).norm() / unit, 0.08) << k;
  // The mesh and the detector agree: the review check of this fit is far under the flag.
  EXPECT_LT(review_distance(vertices, d->points), kReviewFlag);
  // The same fit 30 px to the side is far off in the review check's units.
  Eigen::Matrix2Xd shifted = vertices;
  shifted.row(0).array() += 30;
  EXPECT_GT(review_distance(shifted, d->points), kReviewLost);
}

TEST(LandmarkDetector, BlackFrameGivesNoFaceWithItsReason) {
  const cv::Mat black(288, 360, CV_8UC3, cv::Scalar::all(0));
  std::string why;
  EXPECT_FALSE(shared_landmark_detector().detect(black, &why).has_value());
  EXPECT_NE(why.find("no face"), std::string::npos) << why;
  ShapeBasis basis(test::real_model(), default_animation_units());
  why.clear();
  EXPECT_FALSE(detect_fit(basis, black, DetectorChoice::landmarks, false, &why).has_value());
  EXPECT_FALSE(why.empty());
}

TEST(LandmarkDetector, MissingModelFileNamesItAndThePackage) {
  try {
    LandmarkDetector d("/nonexistent/shape_predictor_68_face_landmarks.dat");
    FAIL() << "a missing model file must throw";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("/nonexistent/shape_predictor_68_face_landmarks.dat"), std::string::npos) << m;
    EXPECT_NE(m.find("libdlib-data"), std::string::npos) << m;
  }
  const std::string dir = test::temp_dir("bad_predictor");
  test::write_text(dir + "/junk.dat", "not a shape predictor");
  EXPECT_THROW(LandmarkDetector(dir + "/junk.dat"), InputError);
}

TEST(FrameChecks, PoseJumpAndLandmarkDisagreementAreLost) {
  const cv::Mat frame = franck_frame(0);
  const auto d = shared_landmark_detector().detect(frame);
  ASSERT_TRUE(d.has_value());
  ShapeBasis basis(test::real_model(), default_animation_units());
  FrameRecord previous, rec;
  previous.frame = 0;
  previous.b = fit_ibug68(basis, d->points, false).b;
  FrameCheckCounts counts;
  const FrameCheck check = make_frame_check({25, true}, &counts);
  const cv::Mat gray = [&] { cv::Mat g; cv::cvtColor(frame, g, cv::COLOR_BGR2GRAY); return g; }();

  // A frame equal to its predecessor, on a review frame: checked, agrees, not lost.
  rec = previous;
  rec.frame = 25;
  EXPECT_FALSE(check(gray, rec, project_parameters(rec.b, basis), previous).has_value());
  EXPECT_EQ(counts.reviewed, 1);
  EXPECT_LT(rec.review, kReviewFlag);

  // Yaw 20° more than the frame before: a runaway, whatever the texture says.
  rec = previous;
  rec.frame = 1;
  rec.b[1] += 20;
  const auto jump = check(gray, rec, project_parameters(rec.b, basis), previous);
  ASSERT_TRUE(jump.has_value());
  EXPECT_NE(jump->find("pose jumped"), std::string::npos) << *jump;

  // A suspicious step (6° of yaw, not periodic) asks the detector at once; moved 40 px it
  // disagrees by far and the frame is lost.
  rec = previous;
  rec.frame = 3;
  rec.b[1] += 6;
  rec.b[3] += 40;
  const auto away = check(gray, rec, project_parameters(rec.b, basis), previous);
  ASSERT_TRUE(away.has_value());
  EXPECT_NE(away->find("landmark detector"), std::string::npos) << *away;
  EXPECT_EQ(counts.reviewed, 2);
  EXPECT_GT(rec.review, kReviewLost);
}
