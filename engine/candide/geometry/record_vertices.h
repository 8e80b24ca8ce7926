#pragma once
// A frame's projected vertices, derived from its fit when they are needed. A record keeps only
// b; the video's σ and the model are in the ShapeBasis, so the 2×n image points (Eq. 1 and the
// weak perspective projection) are one small product away and need not be stored for every
// frame of a long video (about 1.8 kB a frame for Candide-3's 113 vertices).
#include <Eigen/Core>

#include "candide/core/frame_record.h"
#include "candide/model/shape_basis.h"

namespace candide {

// 2×n image points of r's fit over `basis` (its σ and free units); 2×0 for a frame without a
// fit (empty b).
Eigen::Matrix2Xd record_vertices(const FrameRecord& r, const ShapeBasis& basis);

}  // namespace candide
