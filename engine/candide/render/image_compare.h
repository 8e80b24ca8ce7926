#pragma once
// Comparing two pictures, for golden tests and `candide compare`: the largest and the mean
// absolute difference over all channel values, the PSNR, and how many pixels differ at all.
// No GL here; it lives beside the renderer because it judges the renderer's output.
#include <opencv2/core.hpp>

namespace candide {

struct ImageDifference {
  double max = 0;              // largest |a − b| over pixels and channels
  double mean = 0;             // mean |a − b| over pixels and channels
  double psnr = 0;             // dB, +infinity when identical
  long differing_pixels = 0;   // pixels where any channel differs
};

// a and b must have the same size, depth and channel count (checked by the caller: the
// messages depend on where the images came from). 8- or 16-bit; the peak follows the depth.
ImageDifference compare_images(const cv::Mat& a, const cv::Mat& b);

// A picture of where a and b differ: black where equal, the per-pixel largest channel
// difference stretched so the largest in the image is white (any difference is visible).
cv::Mat difference_image(const cv::Mat& a, const cv::Mat& b);

}  // namespace candide
