#include "candide/texture/per_triangle_warp.h"

#include <opencv2/imgproc.hpp>

namespace candide {

PerTriangleWarp::PerTriangleWarp(const Model& model, const NormalizedImage& image) : model_(model), image_(image) {
  const cv::Rect frame(0, 0, image.settings().width, image.settings().height);
  for (const auto& t : model.triangles) {
    std::vector<cv::Point> poly;
    for (int v : t) poly.emplace_back(cvRound(image.frontal_vertices()(0, v)), cvRound(image.frontal_vertices()(1, v)));
    cv::Rect box = cv::boundingRect(poly) & frame;
    cv::Mat mask(box.size(), CV_8U, cv::Scalar(0));
    for (auto& p : poly) p -= box.tl();
    if (!box.empty()) cv::fillConvexPoly(mask, poly, cv::Scalar(255));
    masks_.push_back(mask);
    boxes_.push_back(box);
  }
}

void PerTriangleWarp::warp(const cv::Mat& gray, const Eigen::Matrix2Xd& landmarks, cv::Mat& out) const {
  out.create(image_.settings().height, image_.settings().width, CV_32F);
  out.setTo(0);
  cv::Mat patch;
  for (size_t k = 0; k < model_.triangles.size(); ++k) {
    const cv::Rect& box = boxes_[k];
    if (box.empty()) continue;
    const auto& t = model_.triangles[k];
    cv::Point2f dst[3], src[3];
    for (int i = 0; i < 3; ++i) {
      dst[i] = cv::Point2f(float(image_.frontal_vertices()(0, t[i]) - box.x), float(image_.frontal_vertices()(1, t[i]) - box.y));
      src[i] = cv::Point2f(float(landmarks(0, t[i])), float(landmarks(1, t[i])));
    }
    const cv::Mat A = cv::getAffineTransform(dst, src);  // destination → source
    cv::warpAffine(gray, patch, A, box.size(), cv::INTER_LINEAR | cv::WARP_INVERSE_MAP, cv::BORDER_REPLICATE);
    cv::Mat patch_f;
    patch.convertTo(patch_f, CV_32F);
    patch_f.copyTo(out(box), masks_[k]);
  }
}

}  // namespace candide
