#include "candide/geometry/record_vertices.h"

#include "candide/geometry/fit.h"

namespace candide {

Eigen::Matrix2Xd record_vertices(const FrameRecord& r, const ShapeBasis& basis) {
  if (r.b.size() == 0) return Eigen::Matrix2Xd(2, 0);
  return project_parameters(r.b, basis);
}

}  // namespace candide
