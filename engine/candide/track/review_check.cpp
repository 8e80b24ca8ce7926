#include "candide/track/review_check.h"

#include "candide/adapt/landmark_detector.h"
#include "candide/model/ibug68_mapping.h"

namespace candide {

double review_distance(const Eigen::Matrix2Xd& fit_vertices, const Eigen::Matrix2Xd& detected68) {
  const Eigen::Matrix2Xd mapped = ibug68_from_vertices(fit_vertices);
  const double unit = outer_eye_corner_distance(detected68);
  if (!(unit > 0)) return std::numeric_limits<double>::infinity();
  return (mapped - detected68).colwise().norm().mean() / unit;
}

std::optional<double> review_frame(const cv::Mat& gray, const Eigen::Matrix2Xd& fit_vertices, std::string* why) {
  const auto d = shared_landmark_detector().detect(gray, why);
  if (!d) return std::nullopt;
  return review_distance(fit_vertices, d->points);
}

}  // namespace candide
