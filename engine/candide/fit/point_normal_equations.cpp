#include "candide/fit/point_normal_equations.h"

#include "candide/geometry/projection.h"

namespace candide {

Eigen::VectorXd point_row_weights(const Eigen::VectorXd& w) { return w.cwiseSqrt().replicate(1, 2).transpose().reshaped(); }

NormalEquations point_normal_equations(const Pose& pose, const Eigen::VectorXd& g, const Eigen::MatrixXd& columns,
                                       const Eigen::Matrix2Xd& target, const Eigen::VectorXd& row_weights,
                                       const Eigen::MatrixXd* blend) {
  const Eigen::Matrix2Xd p = project(pose, g);
  const Eigen::MatrixXd J = projection_jacobian(pose, g, columns);
  const Eigen::Matrix2Xd misses = (blend ? Eigen::Matrix2Xd(p * blend->transpose()) : p) - target;
  return weighted_normal_equations(blend ? blended_jacobian(*blend, J) : J, misses.reshaped(), row_weights);
}

}  // namespace candide
