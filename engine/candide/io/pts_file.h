#pragma once
// iBUG `.pts` landmark files (engine/README.md, "Landmark files"), as menpo and eos read them:
//   version: 1
//   n_points: 113
//   {
//   x y        (one line per point, 1-based pixel coordinates)
//   }
// Internally a landmark is in 0-based pixel-centre coordinates, so file = pixel + 1. For
// Candide the points are the 113 projected vertices in model order.
#include <Eigen/Core>
#include <string>

namespace candide {

// Throws InputError with one sentence naming the file and line for a wrong header, a count
// that does not match the points listed, a value that is not a number, or a missing brace.
// Any point count is accepted here; the caller checks it against its model.
Eigen::Matrix2Xd read_pts(const std::string& path);

// Writes atomically; throws InputError for a coordinate that is not finite.
void write_pts(const std::string& path, const Eigen::Matrix2Xd& landmarks);

}  // namespace candide
