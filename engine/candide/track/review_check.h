#pragma once
// The second opinion on a track: every N frames the landmark detector's 68 points are
// compared with the fit's mesh at the same iBUG points (model/ibug68_mapping), the mean distance
// given in units of the detector's outer-eye-corner distance. Two independent methods that
// disagree mark a frame a person should look at (flagged above kReviewFlag); one that
// disagrees by far more than any fit error (kReviewLost) is the landmarks' verdict that the
// track ran away, and the frame is lost.
#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <optional>
#include <string>

#include "candide/io/frame_table.h"

namespace candide {

// Defaults: the review check every 25 frames, flagged above 0.08. kReviewLost: a whole
// outer-eye-corner distance on average would be half a face off; a third is past any fit
// that still covers the face's features (the worst kept fits here are 0.1–0.15).
inline constexpr int kReviewEvery = 25;
inline constexpr double kReviewFlag = 0.08;
inline constexpr double kReviewLost = 0.35;

// The mean distance between the fit's iBUG points (from its 2×113 projected vertices) and
// the detector's 2×68, over the detector's outer-eye-corner distance.
double review_distance(const Eigen::Matrix2Xd& fit_vertices, const Eigen::Matrix2Xd& detected68);

// review_distance of the fit against the shared landmark detector on `gray`: its points
// placed in the box around the fit's face (adapt/landmark_detector.h, face_box_around), and
// where they disagree by more than kReviewFlag (or the box is under kSmallestBox pixels) its
// points in the face it detects itself; nothing (with `why`) when that detection finds no face.
inline constexpr int kSmallestBox = 16;
std::optional<double> review_frame(const cv::Mat& gray, const Eigen::Matrix2Xd& fit_vertices, std::string* why = nullptr);

inline bool flagged_for_review(const FrameRecord& r, double threshold = kReviewFlag) {
  return r.review == r.review && r.review > threshold;  // NaN: not checked, not flagged
}

}  // namespace candide
