#pragma once
// The linearisation of weighted point misses, Σ_k w_k ‖l_k − target_k‖², where the landmarks
// l are the projected vertices (Eq. 2) of a shape g under a pose, or blends of them: the
// Gauss–Newton normal equations the landmark fit (fit/landmark_fit.h) and a key frame's
// re-fit (fit/key_refit.h) both start each step from. Each solver then adds its own terms
// (a pull) and holds its own bounds (marquardt_step.h: BoundedNormalEquations).
#include <Eigen/Core>

#include "candide/fit/marquardt_step.h"
#include "candide/geometry/pose.h"

namespace candide {

// √w_k on both rows of point k ([u0 v0 u1 v1 …]): weighted_normal_equations' row weights for
// one weight a point.
Eigen::VectorXd point_row_weights(const Eigen::VectorXd& w);

// H = JᵀWJ, g = JᵀWr at the shape g under `pose`: r the misses of the projected vertices (of
// their blends, blend m×n, when `blend` is given) from `target`, J their Jacobian over the
// pose and the deformation `columns` (projection.h: projection_jacobian), `row_weights` from
// point_row_weights.
NormalEquations point_normal_equations(const Pose& pose, const Eigen::VectorXd& g, const Eigen::MatrixXd& columns,
                                       const Eigen::Matrix2Xd& target, const Eigen::VectorXd& row_weights,
                                       const Eigen::MatrixXd* blend = nullptr);

}  // namespace candide
