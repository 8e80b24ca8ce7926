#pragma once
// Projection of a deformed Candide shape into the image, and its analytic Jacobian.
#include <Eigen/Core>

#include "candide/geometry/pose.h"

namespace candide {

// Image points of the shape g (3n, interleaved): column i is vertex i in pixels.
void project(const Pose& pose, const Eigen::VectorXd& g, Eigen::Matrix2Xd& out);
Eigen::Matrix2Xd project(const Pose& pose, const Eigen::VectorXd& g);

// Number of pose parameters in b: θx, θy, θz (degrees), tx, ty (pixels), s.
constexpr int kPoseParams = 6;

// Jacobian of the stacked image points [u0 v0 u1 v1 …] (2n) with respect to
// [θx θy θz tx ty s  c_1 … c_m], where g = g0 + Σ c_j D_j and `g` is the current shape. The
// angle columns are per degree. `deformation` holds the columns D_j (3n×m): the free
// animation units, optionally followed by shape units.
Eigen::MatrixXd projection_jacobian(const Pose& pose, const Eigen::VectorXd& g, const Eigen::MatrixXd& deformation);

// The Jacobian of stacked points that are blends of the vertices (point k = Σ_i blend(k, i)·p_i,
// blend m×n) from J, the Jacobian of the stacked vertices (2n rows): since the projection is
// affine (Eq. 2), a blend of vertices moves as the same blend of their rows. 2m rows.
Eigen::MatrixXd blended_jacobian(const Eigen::MatrixXd& blend, const Eigen::MatrixXd& J);

}  // namespace candide
