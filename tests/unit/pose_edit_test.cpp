// The mouse's pose edits (geometry/pose_edit.h) against their meaning on screen: after
// turn_about(p, c, angle, factor), every projected vertex is where turning the old
// projection by `angle` about c (image axes, y down) and scaling it by `factor` about c puts
// it — computed here on the image points, independently of how the pose is changed.
#include <gtest/gtest.h>

#include <cmath>

#include "candide/geometry/pose_edit.h"
#include "candide/geometry/projection.h"
#include "candide/io/wfm_reader.h"

namespace candide {
namespace {

const Model& candide3() {
  static const Model m = read_model_file(std::string(CANDIDE_ASSETS_DIR) + "/candide3.wfm");
  return m;
}

void expect_turned(const Pose& before, const Eigen::Vector2d& c, double angle, double factor) {
  const Eigen::Matrix2Xd old_points = project(before, candide3().mean);
  Pose after = before;
  turn_about(after, c, angle, factor);
  const Eigen::Matrix2Xd new_points = project(after, candide3().mean);
  Eigen::Matrix2d turn;
  turn << std::cos(angle), -std::sin(angle), std::sin(angle), std::cos(angle);
  for (int i = 0; i < old_points.cols(); ++i) {
    const Eigen::Vector2d expected = c + factor * turn * (old_points.col(i) - c);
    EXPECT_LT((new_points.col(i) - expected).norm(), 1e-9)
        << "vertex " << i << " for angle " << angle << ", factor " << factor;
  }
}

TEST(PoseEdit, TurnAboutTurnsAndScalesTheProjectionAboutThePoint) {
  Pose p;
  p.rx = 12;
  p.ry = -25;
  p.rz = 7;
  p.tx = 180;
  p.ty = 140;
  p.scale = 90;
  expect_turned(p, Eigen::Vector2d(150, 120), 0.3, 1.0);    // a turn clockwise on screen
  expect_turned(p, Eigen::Vector2d(150, 120), -0.8, 1.0);   // and the other way
  expect_turned(p, Eigen::Vector2d(200, 90), 0.0, 1.25);    // a scale about a point off the face
  expect_turned(p, Eigen::Vector2d(0, 0), 0.5, 0.8);        // both, about the image corner
}

TEST(PoseEdit, TurningAboutTheCentreOfTheMeshKeepsItInPlace) {
  Pose p;
  p.tx = 100;
  p.ty = 60;
  p.scale = 50;
  turn_about(p, Eigen::Vector2d(100, 60), 1.0, 2.0);
  EXPECT_DOUBLE_EQ(p.tx, 100);
  EXPECT_DOUBLE_EQ(p.ty, 60);
  EXPECT_DOUBLE_EQ(p.scale, 100);
  // θz is image roll with y flipped: a clockwise screen turn of 1 rad is −57.3°.
  EXPECT_NEAR(p.rz, -1.0 / kDegToRad, 1e-12);
}

TEST(PoseEdit, KeyPosesBeyondSixtyDegreesOfTiltAreImplausible) {
  Pose p;
  EXPECT_TRUE(is_plausible_key_pose(p));
  p.ry = 60;
  EXPECT_TRUE(is_plausible_key_pose(p));
  p.ry = 60.5;
  EXPECT_FALSE(is_plausible_key_pose(p));
  p.ry = 0;
  p.rx = -61;
  EXPECT_FALSE(is_plausible_key_pose(p));
}

}  // namespace
}  // namespace candide
