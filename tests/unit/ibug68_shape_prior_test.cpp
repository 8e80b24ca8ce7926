// The shape prior of the landmark start (adapt/ibug68_start.h): σ fitted to a detector's 68
// points is weighed against a person's spread, so the points' noise does not go into σ.
// People drawn as `candide synth --random-shape` draws them, frontal, 200 px per model unit,
// their 68 iBUG points given the modelled detector noise (0.025 model units a point and
// axis, 5 px here).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "candide/adapt/ibug68_start.h"
#include "candide/model/ibug68_mapping.h"
#include "candide/fit/landmark_fit.h"
#include "candide/geometry/fit.h"
#include "candide/geometry/projection.h"
#include "test_support.h"

using namespace candide;

namespace {

const ShapeBasis& mean_shape() {
  static const ShapeBasis b(test::real_model(), default_animation_units());
  return b;
}

// Every unit non-zero, |σ_j| in [0.05, 0.3] with a random sign (synth --random-shape).
Eigen::VectorXd person(std::mt19937& rng) {
  std::uniform_real_distribution<double> size(0.05, 0.3);
  std::bernoulli_distribution sign(0.5);
  Eigen::VectorXd s(static_cast<Eigen::Index>(test::real_model().shape_units.size()));
  for (Eigen::Index j = 0; j < s.size(); ++j) s[j] = (sign(rng) ? 1 : -1) * size(rng);
  return s;
}

Eigen::VectorXd frontal_pose() {
  Eigen::VectorXd b = Eigen::VectorXd::Zero(kPoseParams + mean_shape().free_count());
  b << 3, -4, 2, 360, 288, 200, 0.1, 0, 0, 0.05, 0, 0;
  return b;
}

// Mean |σ̂ − σ| over the units a frontal view moves in the image plane (not the two depth units).
double image_plane_error(const Eigen::VectorXd& sigma, const Eigen::VectorXd& truth) {
  double sum = 0;
  int n = 0;
  for (Eigen::Index j = 0; j < sigma.size(); ++j) {
    const std::string& name = test::real_model().shape_units[j].name;
    if (name == "Cheeks z" || name == "Nose z-extension") continue;
    sum += std::abs(sigma[j] - truth[j]);
    ++n;
  }
  return sum / n;
}

double vertex_error(const LandmarkFitResult& r, const Eigen::VectorXd& b, const ShapeBasis& truth) {
  ShapeBasis fitted = mean_shape();
  fitted.set_shape_parameters(r.sigma);
  return (project_parameters(r.b, fitted) - project_parameters(b, truth)).colwise().norm().mean();
}

}  // namespace

TEST(Ibug68ShapePrior, WeighsThePointsNoiseAgainstAPersonsSpread) {
  // μ = (0.025 s / 0.25)² pixels² per unit²: 400 at 200 px per unit, four times that at twice the size.
  EXPECT_DOUBLE_EQ(ibug68_shape_pull(200), 400);
  EXPECT_DOUBLE_EQ(ibug68_shape_pull(400), 1600);
}

TEST(Ibug68ShapePrior, KeepsDetectorNoiseOutOfSigma) {
  std::mt19937 rng(17);
  std::normal_distribution<double> noise(0.0, kIbug68PointNoise * 200);
  const Eigen::MatrixXd blend = ibug68_blend_matrix(113);
  const int draws = 8;
  double prior_sigma = 0, weak_sigma = 0, mean_shape_sigma = 0, prior_px = 0, weak_px = 0;
  for (int d = 0; d < draws; ++d) {
    const Eigen::VectorXd sigma = person(rng);
    ShapeBasis truth = mean_shape();
    truth.set_shape_parameters(sigma);
    const Eigen::VectorXd b = frontal_pose();
    Eigen::Matrix2Xd points = ibug68_from_vertices(project_parameters(b, truth));
    for (int k = 0; k < points.cols(); ++k) points.col(k) += Eigen::Vector2d(noise(rng), noise(rng));
    const LandmarkFitResult prior = fit_ibug68(mean_shape(), points, true);
    // The same fit with the landmark fit's own pull (1 px² per unit²), as the start had it.
    const LandmarkFitResult weak =
        fit_blended_landmarks(mean_shape(), blend, points, &ibug68_fit_weights(), {}, ShapeUnitSolve{});
    prior_sigma += image_plane_error(prior.sigma, sigma) / draws;
    weak_sigma += image_plane_error(weak.sigma, sigma) / draws;
    mean_shape_sigma += image_plane_error(Eigen::VectorXd::Zero(sigma.size()), sigma) / draws;
    prior_px += vertex_error(prior, b, truth) / draws;
    weak_px += vertex_error(weak, b, truth) / draws;
  }
  std::printf("mean |σ error|: prior %.3f, weak pull %.3f, mean shape %.3f; vertex error %.2f px against %.2f px\n",
              prior_sigma, weak_sigma, mean_shape_sigma, prior_px, weak_px);
  // Without the prior, the noise goes into σ: further from the person than the mean shape is.
  EXPECT_GT(weak_sigma, mean_shape_sigma);
  EXPECT_LT(prior_sigma, mean_shape_sigma);
  EXPECT_LT(prior_sigma, 0.6 * weak_sigma);
  EXPECT_LT(prior_px, weak_px);
}

TEST(Ibug68ShapePrior, ExactPointsStillGiveThePersonsShape) {
  // The prior must not hold σ at the mean shape when the points are right.
  std::mt19937 rng(5);
  const Eigen::VectorXd sigma = person(rng);
  ShapeBasis truth = mean_shape();
  truth.set_shape_parameters(sigma);
  const Eigen::VectorXd b = frontal_pose();
  const Eigen::Matrix2Xd points = ibug68_from_vertices(project_parameters(b, truth));
  const LandmarkFitResult r = fit_ibug68(mean_shape(), points, true);
  const double mean_shape_error = image_plane_error(Eigen::VectorXd::Zero(sigma.size()), sigma);
  std::printf("exact points: mean |σ error| %.4f (mean shape %.4f), vertex error %.3f px\n",
              image_plane_error(r.sigma, sigma), mean_shape_error, vertex_error(r, b, truth));
  // The prior takes its share (σ about halfway here) but the mesh stays within 0.015 of the
  // eye-centre distance (about 124 px at this scale), the figure the start's budget shows.
  EXPECT_LT(image_plane_error(r.sigma, sigma), 0.6 * mean_shape_error);
  EXPECT_LT(vertex_error(r, b, truth), 0.015 * 124);
}
