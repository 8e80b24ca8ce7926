#include "candide/geometry/pose_edit.h"

#include <cmath>

namespace candide {

void turn_about(Pose& p, const Eigen::Vector2d& c, double angle, double factor) {
  const double cs = std::cos(angle), sn = std::sin(angle);
  const Eigen::Vector2d t(p.tx - c.x(), p.ty - c.y());
  p.tx = c.x() + factor * (cs * t.x() - sn * t.y());
  p.ty = c.y() + factor * (sn * t.x() + cs * t.y());
  p.rz -= angle / kDegToRad;
  p.scale *= factor;
}

bool is_plausible_key_pose(const Pose& p) {
  return std::abs(p.rx) <= kMaxKeyTiltDeg && std::abs(p.ry) <= kMaxKeyTiltDeg;
}

}  // namespace candide
