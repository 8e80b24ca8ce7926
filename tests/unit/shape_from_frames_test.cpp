// The joint shape fit (engine/candide/fit/shape_from_landmarks) on synthetic truth: a person with
// known non-zero shape units seen in K views at different yaw, their 68 iBUG points (or 113
// vertices) projected and given 1 px of Gaussian noise. σ must come back, its error must fall
// as views are added, and the depth units a frontal view cannot see must be recovered once
// the yaw varies.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "candide/fit/shape_from_landmarks.h"
#include "candide/geometry/fit.h"
#include "candide/geometry/projection.h"
#include "candide/model/ibug68_mapping.h"
#include "test_support.h"
#include "candide/util/input_error.h"

using namespace candide;

namespace {

const ShapeBasis& basis() {
  static const ShapeBasis b(test::real_model(), default_animation_units());
  return b;
}

int unit_named(const std::string& name) {
  const auto j = test::real_model().find_shape_unit(name);
  EXPECT_TRUE(j.has_value()) << name;
  return j.value_or(0);
}

// A person: every shape unit non-zero, within ±0.45.
Eigen::VectorXd true_sigma() {
  const int m = static_cast<int>(test::real_model().shape_units.size());
  Eigen::VectorXd s(m);
  for (int j = 0; j < m; ++j) s[j] = (j % 2 ? -1 : 1) * (0.15 + 0.3 * ((j * 7) % 5) / 4.0);
  return s;
}

// View f of K: yaw spread over ±30° (one view: frontal), a little pitch and roll, AUs that
// change from view to view. A face of about 200 px per model unit (the franck stills' size).
Eigen::VectorXd view(int f, int K, std::mt19937& rng) {
  std::uniform_real_distribution<double> au(-0.15, 0.3);  // inside every unit's range (jaw drop ≥ −0.2)
  const double yaw = K == 1 ? 0.0 : -30.0 + 60.0 * f / (K - 1);
  Eigen::VectorXd b(kPoseParams + basis().free_count());
  b << 4 * std::sin(f), yaw, 3 * std::cos(f), 360 + 5 * f, 288 - 2 * f, 200, 0, 0, 0, 0, 0, 0;
  for (int k = kPoseParams; k < b.size(); ++k) b[k] = au(rng);
  return b;
}

struct Trial {
  double mean_seen = 0;  // mean |σ̂ − σ| over the units the points see
  double depth = 0;      // |σ̂ − σ| of "Nose z-extension"
};

Trial run(int K, int draws, bool ibug, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  ShapeBasis person = basis();
  person.set_shape_parameters(true_sigma());
  ShapeFitSettings settings;
  if (ibug) settings.blend = ibug68_blend_matrix(113);
  const std::vector<int> seen = shape_units_seen(basis(), settings.blend ? &*settings.blend : nullptr);
  Trial t;
  for (int d = 0; d < draws; ++d) {
    std::vector<LandmarkFrame> frames(K);
    for (int f = 0; f < K; ++f) {
      Eigen::Matrix2Xd p = project_parameters(view(f, K, rng), person);
      if (ibug) p = ibug68_from_vertices(p);
      for (int k = 0; k < p.cols(); ++k) p.col(k) += Eigen::Vector2d(noise(rng), noise(rng));
      frames[f].points = p;
    }
    const ShapeFitResult r = fit_shape_to_frames(basis(), frames, settings);
    double sum = 0;
    for (int j : seen) sum += std::abs(r.sigma[j] - true_sigma()[j]);
    t.mean_seen += sum / seen.size() / draws;
    const int nose_z = unit_named("Nose z-extension");
    t.depth += std::abs(r.sigma[nose_z] - true_sigma()[nose_z]) / draws;
  }
  return t;
}

}  // namespace

TEST(ShapeFromFrames, ExactLandmarksOfOneViewGiveBackSigmaAndTheFit) {
  ShapeBasis person = basis();
  person.set_shape_parameters(true_sigma());
  std::mt19937 rng(3);
  Eigen::VectorXd truth = view(0, 1, rng);
  truth[1] = 20;  // turned, so the depth units show
  LandmarkFrame frame;
  frame.points = project_parameters(truth, person);
  const ShapeFitResult r = fit_shape_to_frames(basis(), {frame});
  EXPECT_LT((r.sigma - true_sigma()).cwiseAbs().maxCoeff(), 0.01) << r.sigma.transpose();
  EXPECT_LT((r.b[0] - truth).head(6).cwiseAbs().maxCoeff(), 0.05);
  EXPECT_LT(r.rms, 0.05);
  EXPECT_EQ(r.solved_units.size(), test::real_model().shape_units.size());
  EXPECT_TRUE(r.units_at_bound.empty());
}

TEST(ShapeFromFrames, The68PointsSeeEveryUnitButCheeksZ) {
  const Eigen::MatrixXd blend = ibug68_blend_matrix(113);
  const std::vector<int> seen = shape_units_seen(basis(), &blend);
  EXPECT_EQ(seen.size(), test::real_model().shape_units.size() - 1);
  EXPECT_EQ(std::count(seen.begin(), seen.end(), unit_named("Cheeks z")), 0);
  EXPECT_EQ(shape_units_seen(basis(), nullptr).size(), test::real_model().shape_units.size());
}

TEST(ShapeFromFrames, SigmaErrorFallsWithViewsAndDepthIsRecoveredOnceYawVaries) {
  // 68 iBUG points with 1 px noise; 6 draws per K.
  const Trial k1 = run(1, 6, true, 11), k5 = run(5, 6, true, 12), k20 = run(20, 6, true, 13);
  RecordProperty("sigma_error_K1", std::to_string(k1.mean_seen));
  RecordProperty("sigma_error_K5", std::to_string(k5.mean_seen));
  RecordProperty("sigma_error_K20", std::to_string(k20.mean_seen));
  std::printf("mean |σ error| on the seen units: K=1 %.4f, K=5 %.4f, K=20 %.4f; Nose z-extension %.4f %.4f %.4f\n",
              k1.mean_seen, k5.mean_seen, k20.mean_seen, k1.depth, k5.depth, k20.depth);
  EXPECT_GT(k1.mean_seen, k5.mean_seen);
  EXPECT_GT(k5.mean_seen, k20.mean_seen);
  EXPECT_LE(k20.mean_seen, 0.03);
  // A frontal view leaves the nose's depth at its prior (0): the error is about its true
  // value; turned views recover it.
  const double nose_z = std::abs(true_sigma()[unit_named("Nose z-extension")]);
  EXPECT_GT(k1.depth, 0.5 * nose_z);
  EXPECT_LT(k5.depth, 0.3 * nose_z);
  EXPECT_LT(k20.depth, 0.1);
}

TEST(ShapeFromFrames, TheUnitsNotSolvedKeepThePrior) {
  ShapeBasis person = basis();
  person.set_shape_parameters(true_sigma());
  std::mt19937 rng(5);
  LandmarkFrame frame;
  frame.points = project_parameters(view(0, 1, rng), person);
  ShapeFitSettings s;
  s.units = {unit_named("Mouth width")};
  s.prior = Eigen::VectorXd::Constant(true_sigma().size(), 0.125);
  const ShapeFitResult r = fit_shape_to_frames(basis(), {frame}, s);
  for (int j = 0; j < r.sigma.size(); ++j)
    if (j != s.units[0]) {
      EXPECT_EQ(r.sigma[j], 0.125) << test::real_model().shape_units[j].name;
    }
  EXPECT_NE(r.sigma[s.units[0]], 0.125);
}

TEST(ShapeFromFrames, ASigmaPushedPastItsBoundIsReported) {
  Eigen::VectorXd sigma = Eigen::VectorXd::Zero(true_sigma().size());
  const int width = unit_named("Mouth width");
  sigma[width] = 0.9;
  ShapeBasis person = basis();
  person.set_shape_parameters(sigma);
  std::mt19937 rng(5);
  LandmarkFrame frame;
  frame.points = project_parameters(view(0, 1, rng), person);
  ShapeFitSettings s;
  s.lo = -0.5;
  s.hi = 0.5;
  const ShapeFitResult r = fit_shape_to_frames(basis(), {frame}, s);
  EXPECT_DOUBLE_EQ(r.sigma[width], 0.5);
  EXPECT_EQ(std::count(r.units_at_bound.begin(), r.units_at_bound.end(), width), 1);
}

TEST(ShapeFromFrames, BadFramesAreOneSentence) {
  LandmarkFrame few;
  few.points = Eigen::Matrix2Xd::Zero(2, 113);
  few.weights.assign(113, 0.0);
  few.weights[0] = few.weights[1] = few.weights[2] = 1;
  EXPECT_THROW(fit_shape_to_frames(basis(), {few}), InputError);
  std::mt19937 rng(1);
  LandmarkFrame nan;
  nan.points = project_parameters(view(0, 1, rng), basis());
  nan.points(0, 7) = std::nan("");
  try {
    fit_shape_to_frames(basis(), {nan});
    ADD_FAILURE() << "NaN accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("point 7 is not a finite point"), std::string::npos) << e.what();
  }
  EXPECT_THROW(fit_shape_to_frames(basis(), {}), InputError);
}
