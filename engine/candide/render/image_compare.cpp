#include "candide/render/image_compare.h"

#include <cmath>
#include <limits>
#include <opencv2/core.hpp>
#include <stdexcept>

namespace candide {

namespace {
// Per pixel, the largest channel difference, as one-channel float.
cv::Mat largest_channel_difference(const cv::Mat& a, const cv::Mat& b) {
  cv::Mat d;
  cv::absdiff(a, b, d);
  d.convertTo(d, CV_32F);
  if (d.channels() == 1) return d;
  std::vector<cv::Mat> planes;
  cv::split(d, planes);
  cv::Mat m = planes[0];
  for (size_t i = 1; i < planes.size(); ++i) m = cv::max(m, planes[i]);
  return m;
}
}  // namespace

ImageDifference compare_images(const cv::Mat& a, const cv::Mat& b) {
  if (a.size() != b.size() || a.type() != b.type())
    throw std::invalid_argument("compare_images needs images of one size and type");
  ImageDifference r;
  cv::Mat d;
  cv::absdiff(a, b, d);
  d.convertTo(d, CV_64F);
  const double values = static_cast<double>(a.total()) * a.channels();
  cv::minMaxLoc(d.reshape(1), nullptr, &r.max);
  const cv::Scalar total = cv::sum(d);
  r.mean = (total[0] + total[1] + total[2] + total[3]) / values;
  const double mse = d.dot(d) / values;
  const double peak = a.depth() == CV_16U ? 65535.0 : 255.0;
  r.psnr = mse == 0 ? std::numeric_limits<double>::infinity() : 10.0 * std::log10(peak * peak / mse);
  r.differing_pixels = cv::countNonZero(largest_channel_difference(a, b));
  return r;
}

cv::Mat difference_image(const cv::Mat& a, const cv::Mat& b) {
  cv::Mat m = largest_channel_difference(a, b);
  double top = 0;
  cv::minMaxLoc(m, nullptr, &top);
  cv::Mat out;
  m.convertTo(out, CV_8U, top > 0 ? 255.0 / top : 0.0);
  return out;
}

}  // namespace candide
