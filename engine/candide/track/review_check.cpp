#include "candide/track/review_check.h"

#include <limits>

#include "candide/adapt/landmark_detector.h"
#include "candide/model/ibug68_mapping.h"

namespace candide {

namespace {

// review_distance of the fit's iBUG points, mapped once per check.
double mapped_distance(const Eigen::Matrix2Xd& mapped, const Eigen::Matrix2Xd& detected68) {
  const double unit = outer_eye_corner_distance(detected68);
  if (!(unit > 0)) return std::numeric_limits<double>::infinity();
  return (mapped - detected68).colwise().norm().mean() / unit;
}

}  // namespace

double review_distance(const Eigen::Matrix2Xd& fit_vertices, const Eigen::Matrix2Xd& detected68) {
  return mapped_distance(ibug68_from_vertices(fit_vertices), detected68);
}

std::optional<double> review_frame(const cv::Mat& gray, const Eigen::Matrix2Xd& fit_vertices, std::string* why) {
  const LandmarkDetector& detector = shared_landmark_detector();
  const Eigen::Matrix2Xd mapped = ibug68_from_vertices(fit_vertices);
  // The predictor alone, in the box the HOG detector would draw around the fit's face: from
  // there it finds the face's features by itself (with the fit moved by up to 0.3 outer-eye-
  // corner distances, or scaled by 15–20 %, or turned 10°, the distance it gives is a full
  // detection's to 0.003 on franck.mp4's review frames), at a tenth of a detection's cost.
  const cv::Rect box = face_box_around(mapped);
  if (box.width >= kSmallestBox) {
    const double near = mapped_distance(mapped, detector.landmarks_in(gray, box));
    if (near <= kReviewFlag) return near;
  }
  // A disagreement is the detector's to judge from where it finds the face itself: a fit half
  // a face off pulls the predictor with its box (0.21 against the detection's 0.52).
  const auto found = detector.detect(gray, why);
  if (!found) return std::nullopt;
  return mapped_distance(mapped, found->points);
}

}  // namespace candide
