#include "candide/synth/cpu_face_renderer.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>

#include "candide/geometry/pose.h"

namespace candide {

Eigen::VectorXd vertex_depths(const Pose& pose, const Eigen::VectorXd& g) {
  const Eigen::Matrix3d R = rotation_matrix(pose);
  const int n = static_cast<int>(g.size() / 3);
  Eigen::VectorXd z(n);
  for (int i = 0; i < n; ++i) z[i] = R.row(2).dot(g.segment<3>(3 * i));
  return z;
}

template <typename Pixel>
static Pixel sample_bilinear(const cv::Mat& img, double x, double y) {
  x = std::clamp(x, 0.0, img.cols - 1.001);
  y = std::clamp(y, 0.0, img.rows - 1.001);
  const int ix = static_cast<int>(x), iy = static_cast<int>(y);
  const double fx = x - ix, fy = y - iy;
  const Pixel& a = img.at<Pixel>(iy, ix);
  const Pixel& b = img.at<Pixel>(iy, ix + 1);
  const Pixel& c = img.at<Pixel>(iy + 1, ix);
  const Pixel& d = img.at<Pixel>(iy + 1, ix + 1);
  if constexpr (std::is_same_v<Pixel, uint8_t>) {
    const double v = (1 - fy) * ((1 - fx) * a + fx * b) + fy * ((1 - fx) * c + fx * d);
    return cv::saturate_cast<uint8_t>(v);
  } else {
    Pixel out;
    for (int k = 0; k < 3; ++k)
      out[k] = cv::saturate_cast<uint8_t>((1 - fy) * ((1 - fx) * a[k] + fx * b[k]) + fy * ((1 - fx) * c[k] + fx * d[k]));
    return out;
  }
}

template <typename Pixel>
static void rasterize(const Model& model, const cv::Mat& source, const Eigen::Matrix2Xd& sp,
                      const Eigen::Matrix2Xd& tp, const Eigen::VectorXd& depth, cv::Mat& canvas) {
  cv::Mat zbuf(canvas.size(), CV_64F, cv::Scalar(-std::numeric_limits<double>::infinity()));
  for (const auto& t : model.triangles) {
    const double ax = tp(0, t[0]), ay = tp(1, t[0]), bx = tp(0, t[1]), by = tp(1, t[1]), cx = tp(0, t[2]), cy = tp(1, t[2]);
    const double det = (bx - ax) * (cy - ay) - (cx - ax) * (by - ay);
    // Triangles are wound toward +z in the model; with image y pointing down a visible one
    // has a negative signed area here.
    if (det >= 0) continue;
    const int x0 = std::max(0, static_cast<int>(std::floor(std::min({ax, bx, cx}))));
    const int x1 = std::min(canvas.cols - 1, static_cast<int>(std::ceil(std::max({ax, bx, cx}))));
    const int y0 = std::max(0, static_cast<int>(std::floor(std::min({ay, by, cy}))));
    const int y1 = std::min(canvas.rows - 1, static_cast<int>(std::ceil(std::max({ay, by, cy}))));
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) {
        const double wb = ((x - ax) * (cy - ay) - (cx - ax) * (y - ay)) / det;
        const double wc = ((bx - ax) * (y - ay) - (x - ax) * (by - ay)) / det;
        const double wa = 1 - wb - wc;
        if (wa < 0 || wb < 0 || wc < 0) continue;
        const double z = wa * depth[t[0]] + wb * depth[t[1]] + wc * depth[t[2]];
        double& zb = zbuf.at<double>(y, x);
        if (z <= zb) continue;
        zb = z;
        const double sx = wa * sp(0, t[0]) + wb * sp(0, t[1]) + wc * sp(0, t[2]);
        const double sy = wa * sp(1, t[0]) + wb * sp(1, t[1]) + wc * sp(1, t[2]);
        canvas.at<Pixel>(y, x) = sample_bilinear<Pixel>(source, sx, sy);
      }
    }
  }
}

void render_textured_mesh(const Model& model, const cv::Mat& source, const Eigen::Matrix2Xd& source_points,
                          const Eigen::Matrix2Xd& target_points, const Eigen::VectorXd& target_depth,
                          cv::Mat& canvas) {
  CV_Assert(source.type() == canvas.type() && (source.type() == CV_8UC1 || source.type() == CV_8UC3));
  if (source.type() == CV_8UC1)
    rasterize<uint8_t>(model, source, source_points, target_points, target_depth, canvas);
  else
    rasterize<cv::Vec3b>(model, source, source_points, target_points, target_depth, canvas);
}

cv::Mat random_texture(cv::Size size, int seed, double blur_sigma) {
  // Three octaves of blurred noise (σ, 4σ, 12σ) with the coarse ones strongest: like a face,
  // structure at every scale, so an error function has a basin wider than the finest detail.
  cv::RNG rng(static_cast<uint64_t>(seed) * 2654435761u + 1);
  cv::Mat sum(size, CV_32F, cv::Scalar(0));
  const double sigmas[3] = {blur_sigma, 4 * blur_sigma, 12 * blur_sigma};
  const double weights[3] = {0.25, 0.6, 1.0};
  for (int k = 0; k < 3; ++k) {
    cv::Mat noise(size, CV_32F);
    rng.fill(noise, cv::RNG::UNIFORM, 0.0, 1.0);
    cv::GaussianBlur(noise, noise, cv::Size(0, 0), sigmas[k]);
    cv::normalize(noise, noise, 0, 1, cv::NORM_MINMAX);
    sum += weights[k] * noise;
  }
  cv::Mat out;
  cv::normalize(sum, sum, 20, 235, cv::NORM_MINMAX);
  sum.convertTo(out, CV_8U);
  return out;
}

}  // namespace candide
