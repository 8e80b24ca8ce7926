#include "candide/io/landmark_file.h"

#include <Eigen/Eigenvalues>
#include <cmath>

#include "candide/io/ljson_file.h"
#include "candide/io/pts_file.h"
#include "candide/model/ibug68_mapping.h"
#include "candide/util/input_error.h"

namespace candide {

FaceLandmarks read_face_landmarks(const std::string& path, int vertex_count) {
  const Eigen::Matrix2Xd points = is_ljson_path(path) ? read_ljson(path).points : read_pts(path);
  if (points.cols() != vertex_count && points.cols() != kIbug68Count)
    throw InputError("The landmark file '" + path + "' has " + std::to_string(points.cols()) + " points; expected " +
                     std::to_string(vertex_count) + " (Candide-3) or " + std::to_string(kIbug68Count) + " (iBUG).");
  for (Eigen::Index k = 0; k < points.cols(); ++k)
    if (!points.col(k).allFinite())
      throw InputError("The landmark file '" + path + "' has point " + std::to_string(k + 1) + " that is not a finite number.");
  // Points all at one place fit no face: least squares would return a scale of about 0 and
  // a rotation that means nothing, written out as if it were a fit.
  const Eigen::Vector2d extent = points.rowwise().maxCoeff() - points.rowwise().minCoeff();
  if (extent.maxCoeff() < 1.0)
    throw InputError("The landmark file '" + path + "' has its points all at one place (within a pixel across and down).");
  // Points on a line (in any direction) leave the face's other axis unknown: the spread
  // across the line must be at least 2 % of the spread along it (a face's is about 100 %).
  const Eigen::Matrix2Xd centred = points.colwise() - points.rowwise().mean();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> spread(centred * centred.transpose() / double(points.cols()));
  const double across = std::sqrt(std::max(0.0, spread.eigenvalues()[0])), along = std::sqrt(spread.eigenvalues()[1]);
  if (across < 0.02 * along || across < 0.5)
    throw InputError("The landmark file '" + path + "' has its points on one line, which gives no face.");
  return {points, points.cols() == kIbug68Count && vertex_count != kIbug68Count};
}

}  // namespace candide
