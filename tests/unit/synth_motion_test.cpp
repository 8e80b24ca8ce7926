// The synthetic trajectories: they start at the fit, stay in the ranges synth/motion_profile.h
// states (yaw ±30°, pitch ±20°, roll ±15°, the AUs in their ShapeBasis ranges), really use those
// ranges, keep the fast profile's step bound, and are reproducible from the seed.
#include <gtest/gtest.h>

#include <cmath>

#include "candide/geometry/projection.h"
#include "candide/model/shape_basis.h"
#include "candide/synth/motion_profile.h"
#include "test_support.h"
#include "candide/util/input_error.h"

using namespace candide;

namespace {

const cv::Size kImage(720, 576);

// A start like a fit of the franck stills: slightly turned, face about 290 px wide.
Eigen::VectorXd start_fit(const ShapeBasis& basis) {
  Eigen::VectorXd b(kPoseParams + basis.free_count());
  b << 3, -5, 2, 400, 300, 230, Eigen::VectorXd::Zero(basis.free_count());
  b[kPoseParams + 0] = 0.2;   // jaw a little open
  b[kPoseParams + 4] = -0.1;  // brows a little raised
  return b;
}

std::vector<Eigen::VectorXd> trajectory(MotionKind kind, const ShapeBasis& basis, int frames, uint64_t seed) {
  const Eigen::VectorXd b0 = start_fit(basis);
  return make_trajectory(kind, b0, motion_ranges(kind, b0, basis, kImage), frames, seed);
}

// Largest and smallest b_j − start_j over the trajectory.
std::pair<double, double> excursion(const std::vector<Eigen::VectorXd>& t, int j) {
  double lo = 0, hi = 0;
  for (const auto& b : t) {
    lo = std::min(lo, b[j] - t[0][j]);
    hi = std::max(hi, b[j] - t[0][j]);
  }
  return {lo, hi};
}

double largest_step(const std::vector<Eigen::VectorXd>& t, int j) {
  double m = 0;
  for (size_t f = 1; f < t.size(); ++f) m = std::max(m, std::abs(t[f][j] - t[f - 1][j]));
  return m;
}

void expect_in_stated_ranges(const std::vector<Eigen::VectorXd>& t, const ShapeBasis& basis) {
  const double rotation_half[3] = {20, 30, 15};  // pitch, yaw, roll, as synth/motion_profile.h states
  const Eigen::VectorXd& b0 = t[0];
  for (size_t f = 0; f < t.size(); ++f) {
    SCOPED_TRACE("frame " + std::to_string(f));
    const Eigen::VectorXd& b = t[f];
    ASSERT_TRUE(b.allFinite());
    for (int j = 0; j < 3; ++j) EXPECT_LE(std::abs(b[j] - b0[j]), rotation_half[j] + 1e-9) << "rotation " << j;
    EXPECT_LE(std::abs(b[3] - b0[3]), 0.08 * kImage.width + 1e-9);
    EXPECT_LE(std::abs(b[4] - b0[4]), 0.08 * kImage.height + 1e-9);
    EXPECT_LE(std::abs(b[5] / b0[5] - 1), 0.10 + 1e-9);
    for (int j = 0; j < basis.free_count(); ++j) {
      EXPECT_GE(b[kPoseParams + j], basis.range(j).lo - 1e-9) << basis.unit_codes()[j];
      EXPECT_LE(b[kPoseParams + j], basis.range(j).hi + 1e-9) << basis.unit_codes()[j];
    }
  }
}

}  // namespace

TEST(SynthMotion, SmoothStartsAtTheFitStaysInRangeAndVisitsBothEnds) {
  const ShapeBasis basis(test::real_model(), default_animation_units());
  const auto t = trajectory(MotionKind::smooth, basis, 250, 7);
  ASSERT_EQ(t.size(), 250u);
  EXPECT_EQ(t[0], start_fit(basis));  // exactly the fit, not a rounding of it
  expect_in_stated_ranges(t, basis);
  // Within 250 frames every rotation reaches near both ends of its range (so a trajectory
  // that barely moved would fail), and every AU spans most of its range.
  const double rotation_half[3] = {20, 30, 15};
  for (int j = 0; j < 3; ++j) {
    const auto [lo, hi] = excursion(t, j);
    EXPECT_LT(lo, -0.95 * rotation_half[j]) << "rotation " << j;
    EXPECT_GT(hi, 0.95 * rotation_half[j]) << "rotation " << j;
  }
  for (int j = 0; j < basis.free_count(); ++j) {
    const auto [lo, hi] = excursion(t, kPoseParams + j);
    const UnitRange r = basis.range(j);
    EXPECT_GT(hi - lo, 0.9 * (r.hi - r.lo)) << basis.unit_codes()[j];
  }
  // Translation and scale drift, but slowly: smooth means no rotation jumps 3° in a frame.
  EXPECT_GT(excursion(t, 3).second - excursion(t, 3).first, 0.02 * kImage.width);
  EXPECT_GT(excursion(t, 5).second - excursion(t, 5).first, 0.05 * t[0][5]);
  for (int j = 0; j < 3; ++j) EXPECT_LT(largest_step(t, j), 3.0) << "rotation " << j;
}

TEST(SynthMotion, FastMovesUpToFiveDegreesPerFrameAndNoMore) {
  const ShapeBasis basis(test::real_model(), default_animation_units());
  for (uint64_t seed : {1u, 2u, 3u}) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const auto t = trajectory(MotionKind::fast, basis, 250, seed);
    EXPECT_EQ(t[0], start_fit(basis));
    expect_in_stated_ranges(t, basis);
    for (int j = 0; j < 3; ++j) {
      const double step = largest_step(t, j);
      EXPECT_LE(step, 5.0 + 1e-9) << "rotation " << j;
      EXPECT_GT(step, 3.5) << "rotation " << j << " is not fast";
    }
    EXPECT_LE(largest_step(t, 3), 4.0 + 1e-9);
    EXPECT_LE(largest_step(t, 4), 4.0 + 1e-9);
    EXPECT_LE(largest_step(t, 5), 0.02 * t[0][5] + 1e-9);
    for (int j = 0; j < basis.free_count(); ++j) EXPECT_LE(largest_step(t, kPoseParams + j), 0.1 + 1e-9);
  }
}

TEST(SynthMotion, SameSeedSameTrajectoryOtherSeedAnother) {
  const ShapeBasis basis(test::real_model(), default_animation_units());
  for (MotionKind kind : {MotionKind::smooth, MotionKind::fast}) {
    SCOPED_TRACE(to_string(kind));
    const auto a = trajectory(kind, basis, 120, 11), again = trajectory(kind, basis, 120, 11);
    const auto other = trajectory(kind, basis, 120, 12);
    double same = 0, differ = 0;
    for (size_t f = 0; f < a.size(); ++f) {
      same = std::max(same, (a[f] - again[f]).cwiseAbs().maxCoeff());
      differ = std::max(differ, (a[f].head<3>() - other[f].head<3>()).cwiseAbs().maxCoeff());
    }
    EXPECT_EQ(same, 0.0);
    EXPECT_GT(differ, 5.0);  // degrees: another seed is another head motion, not a rounding
  }
}

TEST(SynthMotion, BadProfileOrStartIsRefused) {
  EXPECT_EQ(motion_kind_from_string("fast"), MotionKind::fast);
  EXPECT_THROW(motion_kind_from_string("wobbly"), InputError);
  const ShapeBasis basis(test::real_model(), default_animation_units());
  Eigen::VectorXd b = start_fit(basis);
  b[kPoseParams + 4] = 0.9;  // brow lowerer past +0.5 folds the mesh: not a start
  EXPECT_THROW(motion_ranges(MotionKind::smooth, b, basis, kImage), InputError);
  EXPECT_THROW(make_trajectory(MotionKind::smooth, start_fit(basis),
                               motion_ranges(MotionKind::smooth, start_fit(basis), basis, kImage), 0, 1),
               InputError);
}
