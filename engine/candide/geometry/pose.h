#pragma once
// Weak-perspective head pose (Eq. 2; engine/README.md, "Coordinates and the pose"):
// p_i = s · P2(R · P_i) + t, R = Rz·Ry·Rx, angles in degrees, P2 keeps x and flips y (image rows
// grow down), s in pixels per model unit.
#include <Eigen/Core>

namespace candide {

struct Pose {
  double rx = 0, ry = 0, rz = 0;  // degrees
  double tx = 0, ty = 0;          // pixels
  double scale = 1;               // pixels per model unit (the paper's λ·tz)
};

constexpr double kDegToRad = 0.017453292519943295;

Eigen::Matrix3d rotation_matrix(const Pose& pose);

// Euler angles (degrees) of R = Rz·Ry·Rx. Near |θy| = 90° the split of x and z is arbitrary.
void euler_from_rotation(const Eigen::Matrix3d& R, double& rx, double& ry, double& rz);

// An angle in degrees brought into [−180°, 180°).
double wrap_degrees(double a);

// The paper's 2×4 matrix M (Eq. 2): (u, v)ᵀ = M (X, Y, Z, 1)ᵀ.
Eigen::Matrix<double, 2, 4> camera_matrix(const Pose& pose);

// Inverse of camera_matrix for a general affine M: the 2×3 part is orthonormalised (the
// closest scaled rotation rows, via SVD), so any affine camera gives a valid pose.
Pose pose_from_camera_matrix(const Eigen::Matrix<double, 2, 4>& M);

}  // namespace candide
