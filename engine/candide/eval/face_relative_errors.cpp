#include "candide/eval/face_relative_errors.h"

#include <array>
#include <cmath>

namespace candide {
namespace {
// The subject's right eye (outer corner, upper lid ×2, inner corner, lower lid ×2), then
// the left (model/ibug68_mapping.cpp names them).
constexpr std::array<int, 6> kRightEye = {53, 98, 106, 56, 108, 100};
constexpr std::array<int, 6> kLeftEye = {23, 105, 97, 20, 99, 107};

Eigen::Vector2d centre(const Eigen::Matrix2Xd& v, const std::array<int, 6>& eye) {
  Eigen::Vector2d c = Eigen::Vector2d::Zero();
  for (int i : eye) c += v.col(i);
  return c / double(eye.size());
}
}  // namespace

double eye_centre_distance(const Eigen::Matrix2Xd& vertices) {
  return (centre(vertices, kRightEye) - centre(vertices, kLeftEye)).norm();
}

RelativeErrors relative_errors(const std::vector<Eigen::Matrix2Xd>& truth, const std::vector<FrameErrors>& errors,
                               double threshold) {
  RelativeErrors r;
  r.threshold = threshold;
  if (errors.empty() || truth.size() != errors.size()) return r;
  r.frame0_px = errors[0].vertex_px;
  r.frame0_fraction = errors[0].vertex_px / eye_centre_distance(truth[0]);
  std::vector<double> px, fraction;
  std::vector<int> frames;
  int above = 0;
  for (size_t f = 1; f < errors.size(); ++f) {
    if (std::isnan(errors[f].vertex_px)) continue;  // lost with no fit: not measured
    const double d = eye_centre_distance(truth[f]);
    frames.push_back(static_cast<int>(f));
    px.push_back(errors[f].vertex_px);
    fraction.push_back(errors[f].vertex_px / d);
    if (fraction.back() > threshold) ++above;
  }
  if (!px.empty()) r.share_above = double(above) / px.size();
  r.px = statistics(std::move(px), frames);
  r.fraction = statistics(std::move(fraction), frames);
  return r;
}

}  // namespace candide
