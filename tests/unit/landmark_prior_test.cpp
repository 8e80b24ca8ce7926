// The landmark fit's prior on pitch, yaw and the AUs (fit/landmark_fit.h, LandmarkPrior) and
// the same prior on every frame of the fit over many frames (shape_from_landmarks.h): exact
// points of a pitched, smiling face come back exactly without it, are drawn toward the
// upright neutral face with it, and a prior weight that is not a number ≥ 0 is one sentence.
#include <gtest/gtest.h>

#include <cmath>

#include "candide/model/ibug68_mapping.h"
#include "candide/fit/landmark_fit.h"
#include "candide/fit/shape_from_landmarks.h"
#include "candide/geometry/fit.h"
#include "candide/util/input_error.h"
#include "test_support.h"

using namespace candide;

namespace {

const ShapeBasis& basis() {
  static const ShapeBasis b(test::real_model(), default_animation_units());
  return b;
}

Eigen::VectorXd pitched() {
  Eigen::VectorXd b(12);
  b << 12, -8, 3, 160, 150, 120, 0.4, 0.2, 0, 0, 0, 0;
  return b;
}

}  // namespace

TEST(LandmarkPrior, DrawsPitchYawAndUnitsTowardTheUprightNeutralFace) {
  const Eigen::MatrixXd blend = ibug68_blend_matrix(113);
  const Eigen::Matrix2Xd points = ibug68_from_vertices(project_parameters(pitched(), basis()));
  const LandmarkFitResult free = fit_blended_landmarks(basis(), blend, points);
  EXPECT_NEAR(free.b[0], 12, 1e-6);
  EXPECT_NEAR(free.b[6], 0.4, 1e-6);
  LandmarkPrior prior;
  prior.pitch_pull = 2;  // px² per degree²: comparable to what the points weigh in pitch
  const LandmarkFitResult held = fit_blended_landmarks(basis(), blend, points, nullptr, {}, {}, prior);
  EXPECT_LT(held.b[0], 11.5);
  EXPECT_GT(held.b[0], 0.0);
  EXPECT_NEAR(held.b[1], -8, 1.0) << "a prior on the pitch alone leaves the yaw nearly as it was";
  prior = {};
  prior.yaw_pull = 2;
  prior.unit_pull = 1e4;
  const LandmarkFitResult neutral = fit_blended_landmarks(basis(), blend, points, nullptr, {}, {}, prior);
  EXPECT_GT(neutral.b[1], -7.5);
  EXPECT_LT(std::abs(neutral.b[6]), 0.35) << "the jaw drop is drawn toward 0";
  prior.unit_pull = -1;
  EXPECT_THROW(fit_blended_landmarks(basis(), blend, points, nullptr, {}, {}, prior), InputError);
}

TEST(LandmarkPrior, HoldsEveryFrameOfAShapeFit) {
  LandmarkFrame frame;
  frame.points = ibug68_from_vertices(project_parameters(pitched(), basis()));
  ShapeFitSettings s;
  s.blend = ibug68_blend_matrix(113);
  const ShapeFitResult free = fit_shape_to_frames(basis(), {frame}, s);
  EXPECT_NEAR(free.b[0][0], 12, 0.05);
  s.frame_prior = LandmarkPrior{2, 0, 0};
  const ShapeFitResult held = fit_shape_to_frames(basis(), {frame}, s);
  EXPECT_LT(held.b[0][0], 11.5);
  s.frame_prior = LandmarkPrior{NAN, 0, 0};
  EXPECT_THROW(fit_shape_to_frames(basis(), {frame}, s), InputError);
}
