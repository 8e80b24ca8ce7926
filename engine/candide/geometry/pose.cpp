#include "candide/geometry/pose.h"

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>

namespace candide {

Eigen::Matrix3d rotation_matrix(const Pose& p) {
  using Eigen::AngleAxisd;
  using Eigen::Vector3d;
  return (AngleAxisd(p.rz * kDegToRad, Vector3d::UnitZ()) * AngleAxisd(p.ry * kDegToRad, Vector3d::UnitY()) *
          AngleAxisd(p.rx * kDegToRad, Vector3d::UnitX()))
      .toRotationMatrix();
}

void euler_from_rotation(const Eigen::Matrix3d& R, double& rx, double& ry, double& rz) {
  // R = Rz Ry Rx has R(2,0) = -sin y, R(2,1) = cos y sin x, R(2,2) = cos y cos x,
  // R(1,0) = sin z cos y, R(0,0) = cos z cos y.
  double sy = std::clamp(-R(2, 0), -1.0, 1.0);
  ry = std::asin(sy) / kDegToRad;
  if (std::abs(sy) < 1.0 - 1e-12) {
    rx = std::atan2(R(2, 1), R(2, 2)) / kDegToRad;
    rz = std::atan2(R(1, 0), R(0, 0)) / kDegToRad;
  } else {  // gimbal lock: put everything in z
    rx = 0;
    rz = std::atan2(-R(0, 1), R(1, 1)) / kDegToRad;
  }
}

double wrap_degrees(double a) {
  a = std::fmod(a + 180.0, 360.0);
  if (a < 0) a += 360.0;
  return a - 180.0;
}

Eigen::Matrix<double, 2, 4> camera_matrix(const Pose& p) {
  Eigen::Matrix3d R = rotation_matrix(p);
  Eigen::Matrix<double, 2, 4> M;
  M.block<1, 3>(0, 0) = p.scale * R.row(0);
  M.block<1, 3>(1, 0) = -p.scale * R.row(1);  // P2 flips y
  M(0, 3) = p.tx;
  M(1, 3) = p.ty;
  return M;
}

Pose pose_from_camera_matrix(const Eigen::Matrix<double, 2, 4>& M) {
  Eigen::Matrix<double, 2, 3> B;
  B.row(0) = M.block<1, 3>(0, 0);
  B.row(1) = -M.block<1, 3>(1, 0);  // undo the y flip: B = s · (first two rows of R)
  // Closest matrix with orthogonal rows of equal norm: B = U Σ Vᵀ → s = mean(σ), rows U Vᵀ.
  Eigen::JacobiSVD<Eigen::Matrix<double, 2, 3>> svd(B, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix<double, 2, 3> rows = svd.matrixU() * svd.matrixV().leftCols<2>().transpose();
  Eigen::Matrix3d R;
  R.row(0) = rows.row(0);
  R.row(1) = rows.row(1);
  R.row(2) = R.row(0).cross(R.row(1));
  Pose p;
  p.scale = 0.5 * (svd.singularValues()(0) + svd.singularValues()(1));
  euler_from_rotation(R, p.rx, p.ry, p.rz);
  p.tx = M(0, 3);
  p.ty = M(1, 3);
  return p;
}

}  // namespace candide
