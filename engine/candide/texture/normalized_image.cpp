#include "candide/texture/normalized_image.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <tuple>

#include "candide/util/input_error.h"


namespace candide {

NormalizedImage::NormalizedImage(const Model& model, TextureSettings settings) : settings_(settings) {
  if (settings_.width < 4 || settings_.height < 4 || settings_.width > 4096 || settings_.height > 4096)
    throw InputError("The normalised image must be between 4×4 and 4096×4096 pixels.");
  const int n = model.vertex_count();
  // Extent of the vertices that belong to triangles (unused ones would only waste pixels).
  std::vector<bool> used(n, false);
  for (const auto& t : model.triangles)
    for (int v : t) used[v] = true;
  double xmin = 1e9, xmax = -1e9, ymin = 1e9, ymax = -1e9;
  for (int i = 0; i < n; ++i) {
    if (!used[i]) continue;
    xmin = std::min(xmin, model.mean[3 * i]);
    xmax = std::max(xmax, model.mean[3 * i]);
    ymin = std::min(ymin, model.mean[3 * i + 1]);
    ymax = std::max(ymax, model.mean[3 * i + 1]);
  }
  // Fill the W×H frame on both axes (a non-uniform scale): the destination is a reference
  // geometry, not a photo, so stretching costs nothing and uses every pixel.
  const double W = settings_.width, H = settings_.height;
  const double sx = (W - 1) / (xmax - xmin), sy = (H - 1) / (ymax - ymin);
  frontal_.resize(2, n);
  for (int i = 0; i < n; ++i) {
    frontal_(0, i) = (model.mean[3 * i] - xmin) * sx;
    frontal_(1, i) = (ymax - model.mean[3 * i + 1]) * sy;  // image rows grow down
  }
  // For each pixel centre, the covering triangle; where triangles overlap (eyeballs behind
  // lids) the one nearest the viewer at that point wins, as a z-buffer would decide.
  for (int y = 0; y < settings_.height; ++y) {
    for (int x = 0; x < settings_.width; ++x) {
      double best_z = -std::numeric_limits<double>::infinity();
      Pixel best{};
      bool found = false;
      for (const auto& t : model.triangles) {
        const Eigen::Vector2d A = frontal_.col(t[0]), B = frontal_.col(t[1]), C = frontal_.col(t[2]);
        const double det = (B.x() - A.x()) * (C.y() - A.y()) - (C.x() - A.x()) * (B.y() - A.y());
        if (std::abs(det) < 1e-12) continue;
        const double wb = ((x - A.x()) * (C.y() - A.y()) - (C.x() - A.x()) * (y - A.y())) / det;
        const double wc = ((B.x() - A.x()) * (y - A.y()) - (x - A.x()) * (B.y() - A.y())) / det;
        const double wa = 1 - wb - wc;
        const double eps = -1e-9;  // pixel centres on a shared edge belong to one of the two
        if (wa < eps || wb < eps || wc < eps) continue;
        const double z = wa * model.mean[3 * t[0] + 2] + wb * model.mean[3 * t[1] + 2] + wc * model.mean[3 * t[2] + 2];
        if (z > best_z) {
          best_z = z;
          best = Pixel{x, y, t[0], t[1], t[2], float(wa), float(wb), float(wc)};
          found = true;
        }
      }
      if (found) pixels_.push_back(best);
    }
  }
  // Group by triangle (stable, so each run stays in raster order) and derive, per triangle,
  // the affine map from pixel coordinates to barycentric weights.
  std::stable_sort(pixels_.begin(), pixels_.end(), [](const Pixel& p, const Pixel& q) {
    return std::tie(p.a, p.b, p.c) < std::tie(q.a, q.b, q.c);
  });
  std::vector<int> xs, ys;
  for (int k = 0; k < pixel_count();) {
    WarpTable::Run run{k, 0, pixels_[k].a, pixels_[k].b, pixels_[k].c, {}};
    xs.clear();
    ys.clear();
    for (int e = k; e < pixel_count() && pixels_[e].a == run.a && pixels_[e].b == run.b && pixels_[e].c == run.c; ++e) {
      xs.push_back(pixels_[e].x);
      ys.push_back(pixels_[e].y);
    }
    run.count = static_cast<int>(xs.size());
    const Eigen::Vector2d A = frontal_.col(run.a), B = frontal_.col(run.b), C = frontal_.col(run.c);
    Eigen::Matrix3d T;  // columns: the vertices in homogeneous pixel coordinates
    T << A.x(), B.x(), C.x(), A.y(), B.y(), C.y(), 1, 1, 1;
    const Eigen::Matrix3d to_weights = T.inverse();  // weights = to_weights · (x, y, 1)
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) run.w[i][j] = float(to_weights(i, j));
    table_.add_run(run, xs.data(), ys.data());
    k += run.count;
  }
}

void NormalizedImage::use_isa(WarpIsa isa) {
  if (!warp_isa_available(isa))
    throw std::invalid_argument(std::string("The warp cannot use ") + warp_isa_name(isa) + " on this machine.");
  isa_ = isa;
}

WarpSource NormalizedImage::source_of(const cv::Mat& gray, const Eigen::Matrix2Xd& landmarks) const {
  CV_Assert(gray.type() == CV_8UC1 && gray.cols >= 2 && gray.rows >= 2);
  CV_Assert(landmarks.cols() > table_.max_vertex);
  return {gray.data, gray.step[0], gray.cols, gray.rows};
}

void NormalizedImage::sample(const cv::Mat& gray, const Eigen::Matrix2Xd& landmarks, float* x) const {
  run_warp(isa_, table_, source_of(gray, landmarks), landmarks.data(), WarpOutput::samples, x, nullptr);
}

NormalizedImage::SampleSums NormalizedImage::sample_sums(const cv::Mat& gray, const Eigen::Matrix2Xd& landmarks,
                                                         const float* reference) const {
  // Double accumulators: the sums of ~1300 values up to 255² need more than float's 24 bits
  // to stay exact enough for a difference of norms.
  const WarpSums s =
      run_warp(isa_, table_, source_of(gray, landmarks), landmarks.data(), WarpOutput::sums_and_dot, nullptr, reference);
  return {s.sum, s.sum_sq, s.dot};
}

bool NormalizedImage::warp(const cv::Mat& gray, const Eigen::Matrix2Xd& landmarks, float* x) const {
  if (!settings_.photometric_normalization) {
    sample(gray, landmarks, x);
    return true;  // without normalisation a flat texture is still a texture
  }
  // Zero mean, unit variance (engine/README.md, "The normalised texture": not in the paper). The
  // mean and variance are summed in double while sampling, so the normalisation costs one pass
  // over x.
  const int n = pixel_count();
  const WarpSums s =
      run_warp(isa_, table_, source_of(gray, landmarks), landmarks.data(), WarpOutput::samples_and_sums, x, nullptr);
  const double mean = s.sum / n, var = s.sum_sq / n - mean * mean;
  if (!(var > 1e-6)) {  // flat (or NaN): no texture to compare
    std::fill(x, x + n, 0.0f);
    return false;
  }
  scale_shift(isa_, x, n, static_cast<float>(mean), static_cast<float>(1.0 / std::sqrt(var)));
  return true;
}

bool NormalizedImage::warp(const cv::Mat& gray, const Eigen::Matrix2Xd& landmarks, Eigen::VectorXf& x) const {
  x.resize(pixel_count());
  return warp(gray, landmarks, x.data());
}

cv::Mat NormalizedImage::to_image(const Eigen::VectorXf& x) const {
  cv::Mat img(settings_.height, settings_.width, CV_32F, cv::Scalar(0));
  for (int k = 0; k < pixel_count() && k < x.size(); ++k) img.at<float>(pixels_[k].y, pixels_[k].x) = x[k];
  return img;
}

}  // namespace candide
