// Weak-perspective projection, the camera matrix M, and the analytic Jacobian.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <random>

#include "candide/geometry/fit.h"
#include "candide/geometry/projection.h"
#include "candide/model/shape_basis.h"
#include "test_support.h"
#include "candide/util/input_error.h"

using namespace candide;

TEST(Projection, FrontalIsScaleFlipAndShift) {
  Eigen::VectorXd g(6);
  g << 1, 2, 3, -0.5, 0.25, 7;
  Pose p{0, 0, 0, 100, 50, 10};
  Eigen::Matrix2Xd q = project(p, g);
  EXPECT_DOUBLE_EQ(q(0, 0), 110);  // x kept
  EXPECT_DOUBLE_EQ(q(1, 0), 30);   // y flipped: image rows grow down
  EXPECT_DOUBLE_EQ(q(0, 1), 95);
  EXPECT_DOUBLE_EQ(q(1, 1), 47.5);
}

TEST(Projection, KnownRotations) {
  Eigen::VectorXd g(3);
  g << 1, 0, 0;
  // Yaw +90° (about +y) turns +x into −z: the point projects onto the centre.
  Eigen::Matrix2Xd q = project(Pose{0, 90, 0, 0, 0, 1}, g);
  EXPECT_NEAR(q(0, 0), 0, 1e-12);
  EXPECT_NEAR(q(1, 0), 0, 1e-12);
  // Roll +90° (about +z) turns +x into +y, which is up: image v = −1.
  q = project(Pose{0, 0, 90, 0, 0, 1}, g);
  EXPECT_NEAR(q(0, 0), 0, 1e-12);
  EXPECT_NEAR(q(1, 0), -1, 1e-12);
  // Pitch +90° (about +x) turns +y into +z: a point on +y projects to the centre.
  g << 0, 1, 0;
  q = project(Pose{90, 0, 0, 0, 0, 1}, g);
  EXPECT_NEAR(q(1, 0), 0, 1e-12);
  // R = Rz·Ry·Rx: the order matters and is the documented one.
  Eigen::Matrix3d R = rotation_matrix(Pose{10, 20, 30, 0, 0, 1});
  Eigen::Matrix3d expected = (Eigen::AngleAxisd(30 * kDegToRad, Eigen::Vector3d::UnitZ()) *
                              Eigen::AngleAxisd(20 * kDegToRad, Eigen::Vector3d::UnitY()) *
                              Eigen::AngleAxisd(10 * kDegToRad, Eigen::Vector3d::UnitX())).toRotationMatrix();
  EXPECT_TRUE(R.isApprox(expected, 1e-12));
}

TEST(Pose, EulerRoundTrip) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> a(-80, 80);
  for (int i = 0; i < 200; ++i) {
    Pose p{a(rng), a(rng), a(rng), 0, 0, 1};
    double x, y, z;
    euler_from_rotation(rotation_matrix(p), x, y, z);
    EXPECT_NEAR(x, p.rx, 1e-9);
    EXPECT_NEAR(y, p.ry, 1e-9);
    EXPECT_NEAR(z, p.rz, 1e-9);
  }
}

TEST(Pose, CameraMatrixRoundTrip) {
  Pose p{12, -25, 7, 180.5, 140.25, 95};
  auto M = camera_matrix(p);
  // M applied to a point equals the projection (Eq. 2).
  Eigen::VectorXd g(3);
  g << 0.3, -0.2, 0.1;
  Eigen::Vector2d viaM = M * Eigen::Vector4d(0.3, -0.2, 0.1, 1);
  EXPECT_TRUE(viaM.isApprox(project(p, g).col(0), 1e-12));
  Pose back = pose_from_camera_matrix(M);
  EXPECT_NEAR(back.rx, p.rx, 1e-9);
  EXPECT_NEAR(back.ry, p.ry, 1e-9);
  EXPECT_NEAR(back.rz, p.rz, 1e-9);
  EXPECT_NEAR(back.tx, p.tx, 1e-12);
  EXPECT_NEAR(back.ty, p.ty, 1e-12);
  EXPECT_NEAR(back.scale, p.scale, 1e-9);
}

TEST(Pose, CameraMatrixOrthonormalisesANoisyAffineCamera) {
  Pose p{-8, 15, 3, 10, 20, 50};
  auto M = camera_matrix(p);
  M(0, 0) += 0.4;  // a small shear/scale disturbance
  M(1, 2) -= 0.3;
  Pose back = pose_from_camera_matrix(M);
  EXPECT_NEAR(back.scale, 50, 0.5);
  EXPECT_NEAR(back.ry, 15, 1.0);
  Eigen::Matrix3d R = rotation_matrix(back);
  EXPECT_TRUE((R * R.transpose()).isApprox(Eigen::Matrix3d::Identity(), 1e-12));
}

TEST(Jacobian, MatchesFiniteDifferences) {
  const Model& m = test::real_model();
  ShapeBasis basis(m, default_animation_units());
  Eigen::VectorXd b(kPoseParams + basis.free_count());
  b << 14, -21, 9, 160, 130, 88, 0.3, -0.2, 0.4, 0.1, -0.3, 0.5;
  Eigen::VectorXd g = basis.shape(b.tail(basis.free_count()));
  Eigen::MatrixXd J = projection_jacobian(pose_of(b), g, basis.animation_basis());
  ASSERT_EQ(J.rows(), 2 * m.vertex_count());
  ASSERT_EQ(J.cols(), b.size());
  auto stacked = [&](const Eigen::VectorXd& bb) {
    Eigen::Matrix2Xd q = project_parameters(bb, basis);
    return Eigen::VectorXd(Eigen::Map<Eigen::VectorXd>(q.data(), q.size()));
  };
  for (int k = 0; k < b.size(); ++k) {
    const double h = 1e-5;
    Eigen::VectorXd bp = b, bm = b;
    bp[k] += h;
    bm[k] -= h;
    Eigen::VectorXd numeric = (stacked(bp) - stacked(bm)) / (2 * h);
    EXPECT_LT((numeric - J.col(k)).cwiseAbs().maxCoeff(), 1e-5 * (1 + numeric.cwiseAbs().maxCoeff()))
        << "parameter " << k;
  }
}

TEST(Jacobian, ShapeUnitColumnsToo) {
  const Model& m = test::real_model();
  ShapeBasis basis(m, {});
  Pose p{5, 10, -3, 100, 100, 60};
  Eigen::VectorXd g = basis.base();
  Eigen::MatrixXd J = projection_jacobian(p, g, basis.shape_basis());
  for (int j = 0; j < basis.shape_basis().cols(); ++j) {
    Eigen::VectorXd gp = g + 1e-6 * basis.shape_basis().col(j);
    Eigen::Matrix2Xd d = (project(p, gp) - project(p, g)) / 1e-6;
    Eigen::VectorXd numeric = Eigen::Map<Eigen::VectorXd>(d.data(), d.size());
    EXPECT_LT((numeric - J.col(kPoseParams + j)).cwiseAbs().maxCoeff(), 1e-4);
  }
}

TEST(ShapeBasis, UnknownUnitIsAClearError) {
  EXPECT_THROW(ShapeBasis(test::real_model(), {"Nose growth"}), InputError);
}

TEST(Fit, BoxPlacesTheMeanShapeInside) {
  const Model& m = test::real_model();
  Fit f = fit_from_box(m, 100, 50, 120, 150);
  ShapeBasis basis(m, {});
  Eigen::Matrix2Xd q = project(f.pose, basis.base());
  EXPECT_NEAR(q.row(0).minCoeff(), 100, 1e-9);
  EXPECT_NEAR(q.row(0).maxCoeff(), 220, 1e-9);
  EXPECT_NEAR(0.5 * (q.row(1).minCoeff() + q.row(1).maxCoeff()), 125, 1e-9);
}
