#include "candide/texture/gray_image.h"

#include <opencv2/imgproc.hpp>

namespace candide {

cv::Mat to_gray(const cv::Mat& bgr) {
  if (bgr.type() == CV_8UC1) return bgr;
  cv::Mat g;
  cv::cvtColor(bgr, g, bgr.channels() == 4 ? cv::COLOR_BGRA2GRAY : cv::COLOR_BGR2GRAY);
  return g;
}

}  // namespace candide
