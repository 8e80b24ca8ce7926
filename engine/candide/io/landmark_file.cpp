#include "candide/io/landmark_file.h"

#include "candide/model/ibug68_mapping.h"
#include "candide/io/ljson_file.h"
#include "candide/io/pts_file.h"
#include "candide/util/input_error.h"

namespace candide {

Eigen::Matrix2Xd read_face_landmarks(const std::string& path, int vertex_count) {
  const Eigen::Matrix2Xd points = is_ljson_path(path) ? read_ljson(path).points : read_pts(path);
  if (points.cols() != vertex_count && points.cols() != kIbug68Count)
    throw InputError("The landmark file '" + path + "' has " + std::to_string(points.cols()) + " points; expected " +
                     std::to_string(vertex_count) + " (Candide-3) or " + std::to_string(kIbug68Count) + " (iBUG).");
  return points;
}

}  // namespace candide
