#include "candide/adapt/adapter.h"

#include <algorithm>

#include "candide/geometry/projection.h"

namespace candide {

void clamp_parameters(Eigen::VectorXd& b, const ShapeBasis& basis) {
  b[5] = std::max(b[5], 1e-3);
  for (int j = 0; j < basis.free_count(); ++j) {
    const UnitRange& r = basis.range(j);
    b[kPoseParams + j] = std::clamp(b[kPoseParams + j], r.lo, r.hi);
  }
}

}  // namespace candide
