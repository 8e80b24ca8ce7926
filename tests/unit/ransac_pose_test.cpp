// The pose step of the decoupled adapter (paper §5.2): the minimal affine camera, RANSAC
// with its refit, on 2D–3D matches made from a known pose.
#include <gtest/gtest.h>

#include <random>

#include "candide/adapt/ransac_pose.h"
#include "test_support.h"

using namespace candide;

namespace {

// The pose of tests/unit/synthetic_scene's typical fit: a face about 110 px wide.
const Pose kTruth{4, -8, 3, 160, 125, 90};

// The used vertices of the real Candide mean shape: a face's shallow relief, the hard case
// for an affine camera.
Eigen::Matrix3Xd face_points() {
  const Model& model = test::real_model();
  std::vector<char> used(model.vertex_count(), 0);
  for (const auto& t : model.triangles)
    for (int i : t) used[i] = 1;
  Eigen::Matrix3Xd P(3, model.vertex_count());
  int m = 0;
  for (int i = 0; i < model.vertex_count(); ++i)
    if (used[i]) P.col(m++) = model.vertex(i);
  return P.leftCols(m);
}

Eigen::Matrix2Xd project_points(const Pose& pose, const Eigen::Matrix3Xd& P) {
  const CameraMatrix M = camera_matrix(pose);
  Eigen::Matrix2Xd q = M.leftCols<3>() * P;
  q.colwise() += M.col(3);
  return q;
}

void expect_pose_near(const Pose& p, const Pose& truth, double deg, double px) {
  EXPECT_NEAR(p.rx, truth.rx, deg);
  EXPECT_NEAR(p.ry, truth.ry, deg);
  EXPECT_NEAR(p.rz, truth.rz, deg);
  EXPECT_NEAR(p.tx, truth.tx, px);
  EXPECT_NEAR(p.ty, truth.ty, px);
}


TEST(RansacPose, MinimalSolverRecoversAnExactPoseFromFourMatches) {
  const Eigen::Matrix3Xd P = face_points();
  const Eigen::Matrix2Xd q = project_points(kTruth, P);
  // Random vertex quadruples: the well-conditioned ones must give the pose to rounding.
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> pick(0, static_cast<int>(P.cols()) - 1);
  int solved = 0;
  for (int trial = 0; trial < 50; ++trial) {
    std::vector<int> sample = {pick(rng), pick(rng), pick(rng), pick(rng)};
    CameraMatrix M;
    if (!solve_affine_camera(q, P, sample, M)) continue;
    ++solved;
    EXPECT_TRUE(M.isApprox(camera_matrix(kTruth), 1e-9));
    const Pose p = pose_from_camera_matrix(M);
    expect_pose_near(p, kTruth, 1e-7, 1e-7);
    EXPECT_NEAR(p.scale, kTruth.scale, 1e-7);
  }
  EXPECT_GT(solved, 20) << "most random samples of a face are not degenerate";
}

TEST(RansacPose, MinimalSolverRejectsCoplanarSamples) {
  Eigen::Matrix3Xd P(3, 4);
  P << 0, 1, 0, 1,  //
      0, 0, 1, 1,   //
      0.2, 0.2, 0.2, 0.2;
  const Eigen::Matrix2Xd q = project_points(kTruth, P);
  CameraMatrix M;
  EXPECT_FALSE(solve_affine_camera(q, P, {0, 1, 2, 3}, M));
  P(2, 3) = 0.2 + 1e-3;  // a millimetre of relief on a face-sized square: still degenerate
  EXPECT_FALSE(solve_affine_camera(project_points(kTruth, P), P, {0, 1, 2, 3}, M));
  EXPECT_FALSE(solve_affine_camera(q, P, {0, 1, 2}, M));  // too few
}

TEST(RansacPose, RefineConvergesFromAnOffsetStart) {
  const Eigen::Matrix3Xd P = face_points();
  const Eigen::Matrix2Xd q = project_points(kTruth, P);
  std::vector<int> all(P.cols());
  for (int i = 0; i < P.cols(); ++i) all[i] = i;
  const Pose start{kTruth.rx + 4, kTruth.ry - 4, kTruth.rz + 3, kTruth.tx + 5, kTruth.ty - 5, kTruth.scale * 1.05};
  const Pose p = refine_pose(q, P, all, start, 20);
  expect_pose_near(p, kTruth, 1e-6, 1e-6);
  EXPECT_NEAR(p.scale, kTruth.scale, 1e-6);
}

// 100 matches, 1-px Gaussian noise on each coordinate, 40 of them displaced 5–40 px in a
// random direction (a tracker's gross failures). Returns the true inlier flags.
std::vector<char> corrupt(Eigen::Matrix2Xd& q, std::mt19937& rng, int outliers) {
  const int n = static_cast<int>(q.cols());
  std::normal_distribution<double> noise(0, 1.0);
  std::uniform_real_distribution<double> unit(0, 1);
  for (int k = 0; k < n; ++k) q.col(k) += Eigen::Vector2d(noise(rng), noise(rng));
  std::vector<char> outlier(n, 0);
  for (int k = 0; k < outliers; ++k) {
    int i;
    do i = static_cast<int>(unit(rng) * n);
    while (outlier[i]);
    outlier[i] = 1;
    const double r = 5 + 35 * unit(rng), phi = 6.283185307179586 * unit(rng);
    q.col(i) += r * Eigen::Vector2d(std::cos(phi), std::sin(phi));
  }
  return outlier;
}

RansacSettings noisy_settings() {
  RansacSettings s;
  s.threshold_px = 3.0;  // 3σ of the 1-px noise: keeps ~99 % of the inliers
  return s;
}

}  // namespace

// Points filling a head-sized volume (2 × 2.4 × 1.6 model units), a head 240 px wide. The
// volume matters: with 1-px noise, the least-squares fit of the 60 true inliers alone has an
// rms error of ~0.14° here, so 0.5° is a bound RANSAC must reach, not a lucky draw. (On a
// face's shallow relief the same noise allows only ~0.85° — see the next test.)
TEST(RansacPose, RecoversAKnownPoseFromNoisyMatchesWithFortyPercentOutliers) {
  const Pose truth{4, -8, 3, 320, 240, 120};
  int worst_wrong = 0;
  double worst_deg = 0, worst_px = 0;
  for (unsigned seed = 1; seed <= 20; ++seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> unit(0, 1);
    Eigen::Matrix3Xd P(3, 100);
    for (int k = 0; k < P.cols(); ++k) P.col(k) = Eigen::Vector3d(2 * unit(rng) - 1, 2.4 * unit(rng) - 1.2, 1.6 * unit(rng) - 0.8);
    Eigen::Matrix2Xd q = project_points(truth, P);
    const std::vector<char> outlier = corrupt(q, rng, 40);
    const RansacPoseResult r = estimate_pose_ransac(q, P, noisy_settings());
    ASSERT_TRUE(r.ok);
    const Pose& p = r.hypotheses[0].pose;
    expect_pose_near(p, truth, 0.5, 0.5);
    EXPECT_NEAR(p.scale, truth.scale, 0.005 * truth.scale);
    worst_deg = std::max({worst_deg, std::abs(p.rx - truth.rx), std::abs(p.ry - truth.ry), std::abs(p.rz - truth.rz)});
    worst_px = std::max({worst_px, std::abs(p.tx - truth.tx), std::abs(p.ty - truth.ty)});
    int wrong = 0;
    for (int k = 0; k < P.cols(); ++k) wrong += (r.inlier[k] != 0) == (outlier[k] != 0);
    worst_wrong = std::max(worst_wrong, wrong);
  }
  std::cout << "ransac, 20 draws: worst rotation error " << worst_deg << " deg, translation " << worst_px
            << " px, at most " << worst_wrong << " of 100 matches misjudged\n";
  EXPECT_LE(worst_wrong, 5);
}

// On the real face's triangles (the adapter's case) the depth relief is shallow and the
// out-of-plane angles are weakly determined: two good fits on slightly different inlier
// sets can differ by half a degree. RANSAC must explain the true inliers as well as their
// own least-squares fit does.
TEST(RansacPose, MatchesTheFitOfTheTrueInliersOnAFace) {
  const Model& model = test::real_model();
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> unit(0, 1);
  std::uniform_int_distribution<int> pick_tri(0, static_cast<int>(model.triangles.size()) - 1);
  Eigen::Matrix3Xd P(3, 100);
  for (int k = 0; k < P.cols(); ++k) {  // random points on the triangles, not just vertices
    const auto& t = model.triangles[pick_tri(rng)];
    double a = unit(rng), b = unit(rng);
    if (a + b > 1) { a = 1 - a; b = 1 - b; }
    P.col(k) = (1 - a - b) * model.vertex(t[0]) + a * model.vertex(t[1]) + b * model.vertex(t[2]);
  }
  Eigen::Matrix2Xd q = project_points(kTruth, P);
  const std::vector<char> outlier = corrupt(q, rng, 40);
  std::vector<int> truly_in;
  for (int k = 0; k < P.cols(); ++k)
    if (!outlier[k]) truly_in.push_back(k);
  const Pose oracle = refine_pose(q, P, truly_in, kTruth, 20);
  const RansacPoseResult r = estimate_pose_ransac(q, P, noisy_settings());
  ASSERT_TRUE(r.ok);
  const Pose& p = r.hypotheses[0].pose;
  std::cout << "ransac on a face: " << r.samples << " samples (" << r.degenerate << " near-planar), "
            << r.hypotheses[0].inliers << " inliers; error " << p.rx - kTruth.rx << ", " << p.ry - kTruth.ry << ", "
            << p.rz - kTruth.rz << " deg (true-inlier fit: " << oracle.rx - kTruth.rx << ", " << oracle.ry - kTruth.ry
            << ", " << oracle.rz - kTruth.rz << ")\n";
  auto sum_squares = [&](const Pose& pose) {
    const Eigen::VectorXd d = reprojection_distances(pose, q, P);
    double e = 0;
    for (int k : truly_in) e += d[k] * d[k];
    return e;
  };
  std::cout << "  squared reprojection error on the true inliers: " << sum_squares(p) << " (their own fit "
            << sum_squares(oracle) << ")\n";
  EXPECT_LT(sum_squares(p), 1.05 * sum_squares(oracle));
  expect_pose_near(p, oracle, 1.0, 0.3);
  EXPECT_GE(r.hypotheses[0].inliers, 55);
}

TEST(RansacPose, IsDeterministicForASeed) {
  const Eigen::Matrix3Xd P = face_points();
  Eigen::Matrix2Xd q = project_points(kTruth, P);
  std::mt19937 rng(5);
  std::normal_distribution<double> noise(0, 1.0);
  for (int k = 0; k < q.cols(); ++k) q.col(k) += Eigen::Vector2d(noise(rng), noise(rng));
  const RansacPoseResult a = estimate_pose_ransac(q, P), b = estimate_pose_ransac(q, P);
  ASSERT_TRUE(a.ok && b.ok);
  EXPECT_EQ(a.hypotheses[0].pose.ry, b.hypotheses[0].pose.ry);
  EXPECT_EQ(a.inlier, b.inlier);
}

TEST(RansacPose, FailsCleanlyOnTooFewMatches) {
  const Eigen::Matrix3Xd P = face_points().leftCols(3);
  EXPECT_FALSE(estimate_pose_ransac(project_points(kTruth, P), P).ok);
  EXPECT_FALSE(estimate_pose_ransac(Eigen::Matrix2Xd(2, 0), Eigen::Matrix3Xd(3, 0)).ok);
}
