#include "candide/render/reference_scene.h"

#include <opencv2/imgproc.hpp>

#include "candide/geometry/fit.h"
#include "candide/geometry/projection.h"
#include "candide/model/shape_basis.h"
#include "candide/render/mesh_depth.h"

namespace candide {

cv::Mat reference_background(cv::Size size) {
  cv::Mat img(size, CV_8UC3);
  for (int y = 0; y < size.height; ++y)
    for (int x = 0; x < size.width; ++x)
      img.at<cv::Vec3b>(y, x) = cv::Vec3b(static_cast<uchar>(60 + 120 * x / size.width),
                                          static_cast<uchar>(50 + 100 * y / size.height),
                                          static_cast<uchar>(90 + 60 * (x + y) / (size.width + size.height)));
  const int s = std::min(size.width, size.height);
  cv::rectangle(img, cv::Rect(s / 10, s / 10, s / 4, s / 6), cv::Scalar(30, 30, 30), cv::FILLED);
  cv::circle(img, cv::Point(size.width - s / 5, size.height - s / 5), s / 8, cv::Scalar(230, 230, 230), cv::FILLED);
  cv::rectangle(img, cv::Rect(size.width - s / 3, s / 12, s / 5, s / 5), cv::Scalar(40, 160, 220), cv::FILLED);
  return img;
}

cv::Mat reference_pattern(cv::Size size) {
  cv::Mat img(size, CV_8UC3);
  const int cell = std::max(4, std::min(size.width, size.height) / 12);
  for (int y = 0; y < size.height; ++y)
    for (int x = 0; x < size.width; ++x) {
      const bool odd = ((x / cell) + (y / cell)) % 2 != 0;
      const uchar r = static_cast<uchar>(255 * x / size.width), g = static_cast<uchar>(255 * y / size.height);
      img.at<cv::Vec3b>(y, x) = odd ? cv::Vec3b(200, g, r) : cv::Vec3b(40, static_cast<uchar>(255 - g), 255 - r);
    }
  for (int x = 0; x < size.width; x += 4 * cell) cv::line(img, {x, 0}, {x, size.height - 1}, cv::Scalar(255, 255, 255));
  for (int y = 0; y < size.height; y += 4 * cell) cv::line(img, {0, y}, {size.width - 1, y}, cv::Scalar(255, 255, 255));
  return img;
}

Eigen::VectorXd reference_shape(const Model& model) {
  ShapeBasis basis(model, {"AUV11", "AUV2"});
  Eigen::VectorXd alpha(2);
  alpha << 0.3, 0.2;
  return basis.shape(alpha);
}

Pose reference_pose(cv::Size size) {
  Pose p;
  p.rx = 6, p.ry = -14, p.rz = 7;
  p.scale = 0.42 * size.height;
  p.tx = 0.5 * size.width;
  p.ty = 0.5 * size.height;
  return p;
}

void draw_reference_overlay(SceneRenderer& renderer, const Model& model, cv::Size size, Eigen::Vector2d shift) {
  const Eigen::VectorXd g = reference_shape(model);
  Pose previous = reference_pose(size);
  previous.tx -= 0.04 * size.width, previous.ty += 0.02 * size.height, previous.rz -= 4;
  Eigen::Matrix2Xd onion = project(previous, g), current = project(reference_pose(size), g);
  onion.colwise() += shift;
  current.colwise() += shift;
  renderer.begin_frame(size);
  renderer.draw_frame(reference_background(size));
  renderer.draw_onion_skin(onion, FrameStatus::propagated);
  renderer.draw_wireframe(current, FrameStatus::adapted);
  renderer.draw_highlights(current, {5, 31, 64});
}

void draw_reference_textured(SceneRenderer& renderer, const Model& model, cv::Size size) {
  // The source: the frontal mean shape filling a pattern image, so every landmark's UV is known.
  // fit_from_box fits the width; 160 px wide makes the face about 250 px tall, inside 300.
  const cv::Size source_size(240, 300);
  const Fit frontal = fit_from_box(model, 40, 20, 160, 260);
  const Eigen::Matrix2Xd source_points = project(frontal.pose, model.mean);
  ShapeBasis basis(model, {"AUV11", "AUV2", "AUV5"});
  Eigen::VectorXd alpha(3);
  alpha << 0.5, -0.2, 0.4;
  const Eigen::VectorXd g = basis.shape(alpha);
  Pose pose = reference_pose(size);
  pose.rx = -10, pose.ry = 30, pose.rz = 5;
  renderer.begin_frame(size);
  renderer.draw_frame(reference_background(size));
  renderer.draw_textured_model(reference_pattern(source_size), source_points, project(pose, g), vertex_depth(pose, g));
}

cv::Mat reference_texture_mask(const Model& model, cv::Size size) {
  // The mean shape stretched to fill the image in x and y alike, as the normalised image does.
  Eigen::Map<const Eigen::Matrix3Xd> P(model.mean.data(), 3, model.vertex_count());
  const double x0 = P.row(0).minCoeff(), x1 = P.row(0).maxCoeff(), y0 = P.row(1).minCoeff(), y1 = P.row(1).maxCoeff();
  Eigen::Matrix2Xd p(2, P.cols());
  p.row(0) = (P.row(0).array() - x0) / (x1 - x0) * (size.width - 1);
  p.row(1) = (y1 - P.row(1).array()) / (y1 - y0) * (size.height - 1);
  cv::Mat mask(size, CV_8UC1, cv::Scalar(0));
  for (const auto& t : model.triangles) {
    std::vector<cv::Point> tri;
    for (int i : t) tri.emplace_back(cvRound(p(0, i)), cvRound(p(1, i)));
    cv::fillConvexPoly(mask, tri, cv::Scalar(255));
  }
  return mask;
}

void draw_reference_panels(SceneRenderer& renderer, const Model& model, cv::Size size) {
  const cv::Mat mask = reference_texture_mask(model);
  // A texture with structure (two "eyes" and a "mouth" over a gradient), normalised to zero
  // mean and unit variance inside the mask as the texture model's inputs are.
  cv::Mat texture(mask.size(), CV_32F);
  for (int y = 0; y < texture.rows; ++y)
    for (int x = 0; x < texture.cols; ++x) texture.at<float>(y, x) = 0.4f * x + 0.9f * y;
  cv::circle(texture, {13, 15}, 4, cv::Scalar(-20), cv::FILLED);
  cv::circle(texture, {27, 15}, 4, cv::Scalar(-20), cv::FILLED);
  cv::ellipse(texture, {20, 31}, {9, 3}, 0, 0, 360, cv::Scalar(0), cv::FILLED);
  cv::Scalar mean, stddev;
  cv::meanStdDev(texture, mean, stddev, mask);
  texture = (texture - mean[0]) / stddev[0];
  cv::Mat reconstruction;
  cv::GaussianBlur(texture, reconstruction, cv::Size(5, 5), 1.5);
  const cv::Mat residual = texture - reconstruction;

  renderer.begin_frame(size, {0.18f, 0.18f, 0.22f, 1});
  const float w = 2.0f * mask.cols, h = 2.0f * mask.rows;  // each normalised pixel as 2×2
  ImageStyle values;
  values.lo = -2.5f, values.hi = 2.5f, values.mask = mask;
  renderer.draw_image(texture, {20, 20, w, h}, values);
  renderer.draw_image(reconstruction, {120, 20, w, h}, values);
  ImageStyle signed_style = values;
  signed_style.lo = -1.0f, signed_style.hi = 1.0f;  // 0 at mid-grey
  renderer.draw_image(residual, {220, 20, w, h}, signed_style);
  renderer.draw_image(mask, {20, 130, w, h});
  ImageStyle thumb;
  thumb.smooth = true;
  renderer.draw_image(reference_background(cv::Size(160, 120)), {120, 130, 180, 84}, thumb);
}

}  // namespace candide
