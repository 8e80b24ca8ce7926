#include "candide/geometry/projection.h"

#include <Eigen/Geometry>

namespace candide {

void project(const Pose& pose, const Eigen::VectorXd& g, Eigen::Matrix2Xd& out) {
  const Eigen::Matrix<double, 2, 4> M = camera_matrix(pose);
  const int n = static_cast<int>(g.size() / 3);
  out.resize(2, n);
  Eigen::Map<const Eigen::Matrix3Xd> P(g.data(), 3, n);
  out.noalias() = M.leftCols<3>() * P;
  out.colwise() += M.col(3);
}

Eigen::Matrix2Xd project(const Pose& pose, const Eigen::VectorXd& g) {
  Eigen::Matrix2Xd out;
  project(pose, g, out);
  return out;
}

Eigen::MatrixXd projection_jacobian(const Pose& pose, const Eigen::VectorXd& g, const Eigen::MatrixXd& deformation) {
  using Eigen::Matrix3d;
  using Eigen::Vector3d;
  const int n = static_cast<int>(g.size() / 3);
  const int m = static_cast<int>(deformation.cols());
  const double cx = std::cos(pose.rx * kDegToRad), sx = std::sin(pose.rx * kDegToRad);
  const double cy = std::cos(pose.ry * kDegToRad), sy = std::sin(pose.ry * kDegToRad);
  const double cz = std::cos(pose.rz * kDegToRad), sz = std::sin(pose.rz * kDegToRad);
  Matrix3d Rx, Ry, Rz, dRx, dRy, dRz;
  Rx << 1, 0, 0, 0, cx, -sx, 0, sx, cx;
  Ry << cy, 0, sy, 0, 1, 0, -sy, 0, cy;
  Rz << cz, -sz, 0, sz, cz, 0, 0, 0, 1;
  dRx << 0, 0, 0, 0, -sx, -cx, 0, cx, -sx;
  dRy << -sy, 0, cy, 0, 0, 0, -cy, 0, -sy;
  dRz << -sz, -cz, 0, cz, -sz, 0, 0, 0, 0;
  const Matrix3d R = Rz * Ry * Rx;
  // Rows of s·P2·(∂R): the y row is negated because image rows grow down.
  auto image_rows = [&](const Matrix3d& A, double factor) {
    Eigen::Matrix<double, 2, 3> B;
    B.row(0) = factor * A.row(0);
    B.row(1) = -factor * A.row(1);
    return B;
  };
  const double s = pose.scale;
  const Eigen::Matrix<double, 2, 3> Jx = image_rows(Rz * Ry * dRx, s * kDegToRad);
  const Eigen::Matrix<double, 2, 3> Jy = image_rows(Rz * dRy * Rx, s * kDegToRad);
  const Eigen::Matrix<double, 2, 3> Jz = image_rows(dRz * Ry * Rx, s * kDegToRad);
  const Eigen::Matrix<double, 2, 3> Js = image_rows(R, 1.0);
  const Eigen::Matrix<double, 2, 3> Ju = image_rows(R, s);

  Eigen::MatrixXd J(2 * n, kPoseParams + m);
  for (int i = 0; i < n; ++i) {
    const Vector3d P = g.segment<3>(3 * i);
    J.block<2, 1>(2 * i, 0) = Jx * P;
    J.block<2, 1>(2 * i, 1) = Jy * P;
    J.block<2, 1>(2 * i, 2) = Jz * P;
    J(2 * i, 3) = 1;
    J(2 * i + 1, 3) = 0;
    J(2 * i, 4) = 0;
    J(2 * i + 1, 4) = 1;
    J.block<2, 1>(2 * i, 5) = Js * P;
    for (int j = 0; j < m; ++j) J.block<2, 1>(2 * i, kPoseParams + j) = Ju * deformation.block<3, 1>(3 * i, j);
  }
  return J;
}

Eigen::MatrixXd blended_jacobian(const Eigen::MatrixXd& blend, const Eigen::MatrixXd& J) {
  const Eigen::Index n = blend.cols(), m = blend.rows();
  Eigen::MatrixXd out(2 * m, J.cols()), rows(n, J.cols());
  for (int c = 0; c < 2; ++c) {  // c = 0: the u rows, 1: the v rows
    for (Eigen::Index i = 0; i < n; ++i) rows.row(i) = J.row(2 * i + c);
    const Eigen::MatrixXd blended = blend * rows;
    for (Eigen::Index k = 0; k < m; ++k) out.row(2 * k + c) = blended.row(k);
  }
  return out;
}

}  // namespace candide
