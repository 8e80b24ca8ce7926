#include "candide/adapt/feature_tracker.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <opencv2/video/tracking.hpp>

namespace candide {

namespace {

cv::Rect bounding_rect(double x0, double y0, double x1, double y1, double margin, const cv::Rect& frame) {
  return cv::Rect(cv::Point(static_cast<int>(std::floor(x0 - margin)), static_cast<int>(std::floor(y0 - margin))),
                  cv::Point(static_cast<int>(std::ceil(x1 + margin)) + 1, static_cast<int>(std::ceil(y1 + margin)) + 1)) &
         frame;
}

}  // namespace

TrackedFeatures FeatureTracker::track(const cv::Mat& previous, const cv::Mat& current, const Model& model,
                                      const Eigen::Matrix2Xd& projected, const std::vector<int>& triangles) {
  TrackedFeatures out;
  const FeatureSettings& s = settings_;
  if (previous.empty() || current.empty() || previous.type() != CV_8UC1 || current.type() != CV_8UC1 ||
      previous.size() != current.size() || projected.cols() == 0 || triangles.empty() || s.max_features < 1 ||
      !projected.allFinite())
    return out;
  const cv::Rect frame(0, 0, previous.cols, previous.rows);
  const double x0 = projected.row(0).minCoeff(), x1 = projected.row(0).maxCoeff();
  const double y0 = projected.row(1).minCoeff(), y1 = projected.row(1).maxCoeff();

  // Detection on the mesh's box, halved while large (see detection_size_px).
  const cv::Rect box = bounding_rect(x0, y0, x1, y1, 0, frame);
  if (box.width < 8 || box.height < 8) return out;
  cv::Mat detect = previous(box);
  double factor = 1;  // frame pixels per detection pixel
  // The halvings alternate between two owned buffers; neither ever aliases the caller's frame.
  for (int k = 0; std::max(detect.cols, detect.rows) > std::max(16, s.detection_size_px); ++k) {
    cv::Mat& half = k % 2 ? half_ : detect_;
    cv::pyrDown(detect, half);
    detect = half;
    factor *= 2;
  }
  // Mask: the filled front-facing triangles, in 1/16-pixel fixed point for sub-pixel edges.
  constexpr int shift = 4;
  mask_.create(detect.size(), CV_8UC1);
  mask_.setTo(0);
  const double to_fixed = (1 << shift) / factor;
  for (int t : triangles) {
    cv::Point v[3];
    for (int k = 0; k < 3; ++k) {
      const int i = model.triangles[t][k];
      v[k] = cv::Point(cvRound((projected(0, i) - box.x) * to_fixed), cvRound((projected(1, i) - box.y) * to_fixed));
    }
    cv::fillConvexPoly(mask_, v, 3, cv::Scalar(255), cv::LINE_8, shift);
  }
  const int erosion = static_cast<int>(std::ceil(s.mask_erosion_px / factor));
  if (erosion > 0)
    cv::erode(mask_, mask_, cv::getStructuringElement(cv::MORPH_ELLIPSE, {2 * erosion + 1, 2 * erosion + 1}));
  std::vector<cv::Point2f> p0;
  cv::goodFeaturesToTrack(detect, p0, s.max_features, s.quality, std::max(1.0, s.min_distance_px / factor), mask_);
  out.detected = static_cast<int>(p0.size());
  if (p0.empty()) return out;

  // Tracking region: the box grown so that points moving out of it can still be followed.
  const double margin = s.search_margin * std::max(x1 - x0, y1 - y0) + s.window_px;
  const cv::Rect roi = bounding_rect(x0, y0, x1, y1, margin, frame);
  for (cv::Point2f& p : p0)
    p = cv::Point2f(static_cast<float>(p.x * factor + box.x - roi.x), static_cast<float>(p.y * factor + box.y - roi.y));

  // Both pyramids are built once and serve the forward and the backward pass.
  const cv::Size win(s.window_px, s.window_px);
  const int levels = cv::buildOpticalFlowPyramid(previous(roi), pyr0_, win, s.pyramid_levels);
  cv::buildOpticalFlowPyramid(current(roi), pyr1_, win, s.pyramid_levels);
  const cv::TermCriteria stop(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 20, 0.01);
  std::vector<cv::Point2f> p1, back;
  std::vector<uchar> ok1, ok2;
  std::vector<float> err;
  cv::calcOpticalFlowPyrLK(pyr0_, pyr1_, p0, p1, ok1, err, win, levels, stop);
  // Only the points tracked forward inside the region go back (each point is tracked on
  // its own, so dropping the others changes nothing but the work).
  size_t m = 0;
  for (size_t k = 0; k < p0.size(); ++k) {
    if (!ok1[k] || !(p1[k].x >= 0 && p1[k].y >= 0 && p1[k].x <= roi.width - 1 && p1[k].y <= roi.height - 1))
      continue;
    p0[m] = p0[k];
    p1[m] = p1[k];
    ++m;
  }
  p0.resize(m);
  p1.resize(m);
  if (m == 0) return out;
  // The backward pass starts where the forward one ended, not at the answer, so that the
  // check is independent of it.
  cv::calcOpticalFlowPyrLK(pyr1_, pyr0_, p1, back, ok2, err, win, levels, stop);

  const double fb2 = s.forward_backward_px * s.forward_backward_px;
  for (size_t k = 0; k < m; ++k) {
    const double dx = back[k].x - p0[k].x, dy = back[k].y - p0[k].y;
    if (!ok2[k] || !(dx * dx + dy * dy < fb2)) continue;
    out.previous.emplace_back(p0[k].x + roi.x, p0[k].y + roi.y);
    out.current.emplace_back(p1[k].x + roi.x, p1[k].y + roi.y);
  }
  return out;
}

}  // namespace candide
