#include "candide/render/mesh_depth.h"

namespace candide {

Eigen::VectorXd vertex_depth(const Pose& pose, const Eigen::VectorXd& g) {
  const Eigen::RowVector3d z_row = pose.scale * rotation_matrix(pose).row(2);
  const int n = static_cast<int>(g.size() / 3);
  Eigen::Map<const Eigen::Matrix3Xd> P(g.data(), 3, n);
  return (z_row * P).transpose();
}

}  // namespace candide
