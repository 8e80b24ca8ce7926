#pragma once
// Per-vertex depth for the textured model's z-buffer: the weak-perspective projection drops
// z, so the renderer needs it beside the 2D landmarks to hide the far side of a turned head.
#include <Eigen/Core>

#include "candide/geometry/pose.h"

namespace candide {

// s · (R · P_i).z for each vertex of the shape g (3n, interleaved): pixels toward the viewer
// (larger is nearer), on the same scale as the projected landmarks.
Eigen::VectorXd vertex_depth(const Pose& pose, const Eigen::VectorXd& g);

}  // namespace candide
