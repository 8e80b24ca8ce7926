#pragma once
// The usual way to build a normalised image, kept as the baseline our table warp is
// measured against: one cv::warpAffine per triangle, each masked into the destination.
// It is slower by two orders of magnitude and leaves seams where masks meet.
#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "candide/texture/normalized_image.h"

namespace candide {

class PerTriangleWarp {
 public:
  PerTriangleWarp(const Model& model, const NormalizedImage& image);
  // W×H CV_32F normalised image (no photometric normalisation).
  void warp(const cv::Mat& gray, const Eigen::Matrix2Xd& landmarks, cv::Mat& out) const;

 private:
  const Model& model_;
  const NormalizedImage& image_;
  std::vector<cv::Mat> masks_;  // one destination mask per triangle
  std::vector<cv::Rect> boxes_;
};

}  // namespace candide
