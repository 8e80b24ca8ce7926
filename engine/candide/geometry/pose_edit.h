#pragma once
// Edits of a weak-perspective pose a person makes with the mouse, and the range of poses a
// person may accept as a key frame.
#include <Eigen/Core>

#include "candide/geometry/pose.h"

namespace candide {

// Rotates (angle in radians, image axes: x right, y down) and scales the pose about the
// image point c: the projected mesh turns and grows about c. Image-plane roll is θz
// (R = Rz·Ry·Rx, Rz outermost); a turn by `angle` in image axes is −angle in θz, because
// the projection flips y (model y up, image y down).
void turn_about(Pose& p, const Eigen::Vector2d& c, double angle, double factor);

// Beyond this pitch (θx) or yaw (θy), in degrees, a weak-perspective Candide mesh folds
// over itself on screen: such a fit is never kept as a key frame.
inline constexpr double kMaxKeyTiltDeg = 60.0;
bool is_plausible_key_pose(const Pose& p);

}  // namespace candide
