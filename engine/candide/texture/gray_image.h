#pragma once
// The grey conversion shared by everything that feeds the adapters: the normalised image
// (paper §2.2) is sampled from 8-bit grey frames.
#include <opencv2/core.hpp>

namespace candide {

// 8-bit grey of a BGR, BGRA or grey frame (a grey frame is returned as it is, not copied).
cv::Mat to_gray(const cv::Mat& bgr);

}  // namespace candide
