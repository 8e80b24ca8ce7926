// The exhaustive search (§5.1) as the paper describes it, and what the default adds to it:
// the coarse-to-fine levels and the decorrelated exploration directions. Each test starts
// off a frame rendered at a known fit and checks where the search ends.
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include "candide/adapt/exhaustive_search.h"
#include "candide/adapt/exploration_directions.h"
#include "candide/geometry/fit.h"
#include "candide/geometry/projection.h"
#include "template_scene.h"

using namespace candide;

namespace {

struct Scene : test::TemplateScene {
  AdaptResult adapt(const ExhaustiveSettings& settings, const Eigen::VectorXd& start, int* steps = nullptr,
                    int* jacobian_warps = nullptr) {
    TextureError error(basis, image, texture);
    ExhaustiveSettings s = settings;
    s.error = ErrorKind::pca;
    ExhaustiveSearch search(error, s);
    AdaptInput in;
    in.gray = &frame;
    in.start = start;
    AdaptResult r = search.adapt(in);
    if (steps) *steps = search.last_steps();
    if (jacobian_warps) *jacobian_warps = search.last_jacobian_warps();
    EXPECT_EQ(error.evaluations(), r.evaluations);
    return r;
  }
  // The largest parameter error over the rotations (degrees) and translations (pixels).
  double pose_error(const Eigen::VectorXd& b) const { return (b - truth).head(5).cwiseAbs().maxCoeff(); }
};

// Off by less than half of the paper's spacing (1.2°, 1.3 px at N = 11) on every rotation
// and translation: no value of its grid is closer to the truth than the start.
Eigen::VectorXd sub_grid_start(const Eigen::VectorXd& truth) {
  Eigen::VectorXd b = truth;
  b[0] += 0.5; b[1] -= 0.5; b[2] += 0.5;
  b[3] += 0.55; b[4] -= 0.55;
  return b;
}

// Off in every parameter: `deg` on each rotation, `px` on each translation, `zoom` on the
// scale and ±`au` on the AUs, alternately.
Eigen::VectorXd off_start(const Eigen::VectorXd& truth, double deg, double px, double zoom, double au) {
  Eigen::VectorXd b = truth;
  b[0] += deg; b[1] -= deg; b[2] += deg;
  b[3] += px; b[4] -= px;
  b[5] *= 1 + zoom;
  for (int j = kPoseParams; j < b.size(); ++j) b[j] += ((j - kPoseParams) % 2 ? -au : au);
  return b;
}

}  // namespace

TEST(ExhaustiveSearchPaper, EvaluationCountIsDimTimesNTimesTPlusNRefi) {
  Scene s;
  const ExhaustiveSettings paper = paper_exhaustive_settings();
  ASSERT_EQ(paper.values, 11);
  Eigen::VectorXd start = s.truth;
  start[0] += 5; start[3] += 8; start[5] *= 1.05;
  int T = 0;
  const AdaptResult r = s.adapt(paper, start, &T);
  const int dim = kPoseParams + s.basis.free_count();
  ASSERT_GT(T, 1);
  EXPECT_EQ(r.evaluations, long(dim) * paper.values * T + paper.refinement_values);
}

TEST(ExhaustiveSearchPaper, CannotResolveBelowItsGridSpacing) {
  // What the fine levels are for: from a start nearer the truth than one spacing, the
  // paper's search has no better value to move to and stays where it started.
  Scene s;
  const Eigen::VectorXd start = sub_grid_start(s.truth);
  const AdaptResult r = s.adapt(paper_exhaustive_settings(), start);
  EXPECT_GT(s.pose_error(r.b), 0.4);
}

TEST(ExhaustiveSearchCoarseToFine, ResolvesBelowThePapersGridSpacing) {
  Scene s;
  const Eigen::VectorXd start = sub_grid_start(s.truth);
  const AdaptResult r = s.adapt(ExhaustiveSettings{}, start);
  std::printf("sub-grid start: pose error %.3f -> %.3f, vertices %.3f -> %.3f px, %ld evaluations\n",
              s.pose_error(start), s.pose_error(r.b), s.vertex_error(start), s.vertex_error(r.b), r.evaluations);
  EXPECT_LT(s.pose_error(r.b), 0.25);
  EXPECT_LT(s.vertex_error(r.b), 0.5 * s.vertex_error(start));
}

TEST(ExhaustiveSearchCoarseToFine, EndsCloserThanThePaperFromAFarStart) {
  // 5° on every rotation, 8 px on each translation, 10 % on the scale, 0.1 on the AUs.
  Scene s;
  const Eigen::VectorXd start = off_start(s.truth, 5, 8, 0.10, 0.1);
  const AdaptResult paper = s.adapt(paper_exhaustive_settings(), start);
  const AdaptResult fine = s.adapt(ExhaustiveSettings{}, start);
  std::printf("far start: vertices %.3f px -> paper %.3f px (%ld evaluations), default %.3f px (%ld evaluations)\n",
              s.vertex_error(start), s.vertex_error(paper.b), paper.evaluations, s.vertex_error(fine.b),
              fine.evaluations);
  EXPECT_LT(s.vertex_error(fine.b), 0.3);
  EXPECT_LT(s.vertex_error(fine.b), s.vertex_error(paper.b));
  EXPECT_LE(fine.error, paper.error);
}

TEST(ExhaustiveSearchCoarseToFine, PatternMovesReachTheFitInFewerEvaluations) {
  // From a start off in every parameter the fine levels creep toward the minimum one spacing
  // per sweep; repeating each sweep's move gets there with fewer points scored, as close.
  Scene s;
  const Eigen::VectorXd start = off_start(s.truth, 3, 5, 0.06, 0.12);
  ExhaustiveSettings without;
  without.fine_pattern_moves = 0;
  const AdaptResult plain = s.adapt(without, start);
  const AdaptResult pattern = s.adapt(ExhaustiveSettings{}, start);
  std::printf("off start: vertices %.3f px -> %.3f px in %ld evaluations without pattern moves, %.3f px in %ld with\n",
              s.vertex_error(start), s.vertex_error(plain.b), plain.evaluations, s.vertex_error(pattern.b),
              pattern.evaluations);
  EXPECT_LT(pattern.evaluations, plain.evaluations);
  EXPECT_LT(s.vertex_error(pattern.b), 0.3);
}

TEST(ExhaustiveSearchCoarseToFine, NewtonStepsReachTheFitInFewerLevelsAndEvaluations) {
  // The fine levels creep along coupled valleys one spacing a sweep; a Gauss–Newton step at
  // each level's end crosses them, so three levels with it end as close as the four without
  // (the default before it), for fewer evaluations even counting the warps J costs. Without
  // the step three levels end farther off.
  Scene s;
  const Eigen::VectorXd start = off_start(s.truth, 3, 5, 0.06, 0.12);
  ExhaustiveSettings four_plain, three_plain;
  four_plain.fine_newton_step = three_plain.fine_newton_step = false;
  four_plain.fine_levels = 4;
  ASSERT_EQ(ExhaustiveSettings{}.fine_levels, 3);
  const AdaptResult four = s.adapt(four_plain, start), three = s.adapt(three_plain, start);
  int warps = 0;
  const AdaptResult newton = s.adapt(ExhaustiveSettings{}, start, nullptr, &warps);
  std::printf("off start: vertices %.3f px -> four levels %.3f px (%ld evaluations), three %.3f px (%ld), "
              "three with Newton steps %.3f px (%ld evaluations + %d warps)\n",
              s.vertex_error(start), s.vertex_error(four.b), four.evaluations, s.vertex_error(three.b),
              three.evaluations, s.vertex_error(newton.b), newton.evaluations, warps);
  EXPECT_GT(warps, 0);
  EXPECT_LT(newton.evaluations + warps, four.evaluations);
  EXPECT_LE(s.vertex_error(newton.b), s.vertex_error(four.b));
  EXPECT_GT(s.vertex_error(three.b), s.vertex_error(four.b));
}

TEST(ExhaustiveSearchCoarseToFine, NoStepAllowedMeansNoMove) {
  // max_steps bounds every level: 0 keeps the start (the accuracy test's broken adapter).
  Scene s;
  ExhaustiveSettings settings;
  settings.max_steps = 0;
  const Eigen::VectorXd start = sub_grid_start(s.truth);
  const AdaptResult r = s.adapt(settings, start);
  EXPECT_EQ(r.b, start);
}

TEST(ExhaustiveSearchCoarseToFine, AnimationOnlyKeepsThePoseAndSkipsTheFineLevels) {
  // The decoupled adapter's second step: the pose is decided and α alone moves, by the
  // paper's exploration only (dim(b) − 6 parameters, N values, T steps, n_refi), counted
  // as the paper counts it: every point warped, the repeats too (exhaustive_scores_test.cpp).
  Scene s;
  ExhaustiveSettings settings;
  settings.pose_free = false;
  settings.reuse_scores = false;
  Eigen::VectorXd start = sub_grid_start(s.truth);
  for (int j = 0; j < s.basis.free_count(); ++j) start[kPoseParams + j] += 0.15;
  int T = 0;
  const AdaptResult r = s.adapt(settings, start, &T);
  EXPECT_EQ(r.b.head(kPoseParams), start.head(kPoseParams));
  EXPECT_NE(r.b.tail(s.basis.free_count()), start.tail(s.basis.free_count()));
  EXPECT_EQ(r.evaluations, long(s.basis.free_count()) * settings.values * T + settings.refinement_values);
}

TEST(ExplorationDirections, ParametersAreTheIdentity) {
  Scene s;
  const Eigen::MatrixXd D = exploration_directions(ExplorationBasis::parameters, s.truth, s.basis);
  EXPECT_TRUE(D.isIdentity());
}

TEST(ExplorationDirections, ADecorrelatedRotationTurnsTheMeshInPlace) {
  // Each rotation column is 1° of its angle plus the tx, ty, s change that removes what its
  // image motion shares with theirs: the remaining motion is orthogonal to a translation and
  // a zoom, and smaller than the bare rotation's.
  Scene s;
  Eigen::VectorXd b = s.truth;
  b[0] = 12; b[1] = -20; b[2] = 8;  // a turned head, where pitch and yaw move the mesh most
  const int dim = static_cast<int>(b.size());
  const Eigen::MatrixXd D = exploration_directions(ExplorationBasis::decorrelated, b, s.basis);
  ASSERT_EQ(D.rows(), dim);
  ASSERT_EQ(D.cols(), dim);
  EXPECT_EQ(D.rightCols(dim - 3), Eigen::MatrixXd::Identity(dim, dim).rightCols(dim - 3));
  const Eigen::MatrixXd J = projection_jacobian(pose_of(b), s.basis.shape(b.tail(dim - kPoseParams)),
                                                s.basis.animation_basis());
  const Eigen::MatrixXd similarity = J.middleCols(3, 3);
  for (int i = 0; i < 3; ++i) {
    EXPECT_DOUBLE_EQ(D(i, i), 1.0) << "rotation " << i;
    EXPECT_EQ(D.col(i).segment(0, 3).cwiseAbs().sum(), 1.0) << "rotation " << i << " moves another angle";
    const Eigen::VectorXd motion = J * D.col(i);
    const Eigen::VectorXd shared = similarity.transpose() * motion;
    EXPECT_LT(shared.norm(), 1e-9 * similarity.norm() * motion.norm()) << "rotation " << i;
    EXPECT_LT(motion.norm(), J.col(i).norm()) << "rotation " << i;
  }
  for (int i = 0; i < 3; ++i) EXPECT_GT(D.col(i).segment(3, 3).norm(), 0.0) << "rotation " << i << " not compensated";
}
