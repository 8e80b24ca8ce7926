#include "candide/adapt/exploration_directions.h"

#include <Eigen/Dense>

#include "candide/geometry/fit.h"
#include "candide/geometry/projection.h"

namespace candide {

Eigen::MatrixXd exploration_directions(ExplorationBasis kind, const Eigen::VectorXd& b, const ShapeBasis& basis) {
  const int dim = static_cast<int>(b.size());
  Eigen::MatrixXd D = Eigen::MatrixXd::Identity(dim, dim);
  if (kind == ExplorationBasis::parameters) return D;
  // J: the image motion of every vertex per unit of each parameter (2n × dim).
  Eigen::VectorXd g;
  basis.shape_into(b.tail(dim - kPoseParams), g);
  const Eigen::MatrixXd J = projection_jacobian(pose_of(b), g, basis.animation_basis());
  // The similarity part of the image motion: tx, ty and s (columns 3, 4, 5). For each
  // rotation, c = argmin ‖J_rot + J_sim c‖ removes what it shares with them; the rotation's
  // column keeps only what a translation and a zoom cannot do.
  const Eigen::MatrixXd S = J.middleCols(3, 3);
  const Eigen::LDLT<Eigen::Matrix3d> StS(S.transpose() * S);
  for (int i = 0; i < 3; ++i) D.block<3, 1>(3, i) = -StS.solve(S.transpose() * J.col(i));
  return D;
}

}  // namespace candide
