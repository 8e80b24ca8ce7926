#include "texture/normalized_image.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

#include "util/input_error.h"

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
  for (int k = 0; k < pixel_count();) {
    Run run{k, k, pixels_[k].a, pixels_[k].b, pixels_[k].c, {}, {}, {}};
    while (run.end < pixel_count() && pixels_[run.end].a == run.a && pixels_[run.end].b == run.b &&
           pixels_[run.end].c == run.c)
      ++run.end;
    const Eigen::Vector2d A = frontal_.col(run.a), B = frontal_.col(run.b), C = frontal_.col(run.c);
    Eigen::Matrix3d T;  // columns: the vertices in homogeneous pixel coordinates
    T << A.x(), B.x(), C.x(), A.y(), B.y(), C.y(), 1, 1, 1;
    const Eigen::Matrix3d to_weights = T.inverse();  // weights = to_weights · (x, y, 1)
    for (int i = 0; i < 3; ++i) {
      run.wx[i] = float(to_weights(i, 0));
      run.wy[i] = float(to_weights(i, 1));
      run.w1[i] = float(to_weights(i, 2));
    }
    runs_.push_back(run);
    k = run.end;
  }
  for (const auto& p : pixels_) {
    px_.push_back(float(p.x));
    py_.push_back(float(p.y));
  }
}

template <typename PerSample>
void NormalizedImage::for_each_sample(const cv::Mat& gray, const Eigen::Matrix2Xd& landmarks,
                                      PerSample&& per_sample) const {
  CV_Assert(gray.type() == CV_8UC1 && gray.cols >= 2 && gray.rows >= 2);
  const float xmax = static_cast<float>(gray.cols - 1) - 1e-3f, ymax = static_cast<float>(gray.rows - 1) - 1e-3f;
  const size_t step = gray.step[0];
  const uint8_t* data = gray.data;
  const float* PX = px_.data();
  const float* PY = py_.data();
  for (const Run& r : runs_) {
    // q = Σ_k w_k(x, y) · p_k  =  (ax·x + bx·y + cx,  ay·x + by·y + cy)
    const double* pa = &landmarks(0, r.a);
    const double* pb = &landmarks(0, r.b);
    const double* pc = &landmarks(0, r.c);
    const float ax = float(r.wx[0] * pa[0] + r.wx[1] * pb[0] + r.wx[2] * pc[0]);
    const float bx = float(r.wy[0] * pa[0] + r.wy[1] * pb[0] + r.wy[2] * pc[0]);
    const float cx = float(r.w1[0] * pa[0] + r.w1[1] * pb[0] + r.w1[2] * pc[0]);
    const float ay = float(r.wx[0] * pa[1] + r.wx[1] * pb[1] + r.wx[2] * pc[1]);
    const float by = float(r.wy[0] * pa[1] + r.wy[1] * pb[1] + r.wy[2] * pc[1]);
    const float cy = float(r.w1[0] * pa[1] + r.w1[1] * pb[1] + r.w1[2] * pc[1]);
    for (int k = r.begin; k < r.end; ++k) {
      float qx = ax * PX[k] + bx * PY[k] + cx;
      float qy = ay * PX[k] + by * PY[k] + cy;
      // Outside the frame: clamp to the border (replicate), so a fit near the edge still
      // has a defined texture; a fit far outside is judged by the tracker, not here.
      qx = std::min(std::max(qx, 0.0f), xmax);
      qy = std::min(std::max(qy, 0.0f), ymax);
      const int ix = static_cast<int>(qx), iy = static_cast<int>(qy);
      const float fx = qx - ix, fy = qy - iy;
      const uint8_t* r0 = data + iy * step + ix;
      const uint8_t* r1 = r0 + step;
      const float top = r0[0] + fx * (r0[1] - r0[0]);
      const float bottom = r1[0] + fx * (r1[1] - r1[0]);
      per_sample(k, top + fy * (bottom - top));
    }
  }
}

void NormalizedImage::sample(const cv::Mat& gray, const Eigen::Matrix2Xd& landmarks, float* x) const {
  for_each_sample(gray, landmarks, [x](int k, float v) { x[k] = v; });
}

NormalizedImage::SampleSums NormalizedImage::sample_sums(const cv::Mat& gray, const Eigen::Matrix2Xd& landmarks,
                                                         const float* reference) const {
  // Float accumulators per triangle run would lose little, but the sums of ~1300 values up
  // to 255² need more than float's 24 bits to stay exact enough for a difference of norms.
  double sum = 0, sum_sq = 0, dot = 0;
  for_each_sample(gray, landmarks, [&](int k, float v) {
    sum += v;
    sum_sq += double(v) * v;
    dot += double(v) * reference[k];
  });
  return {sum, sum_sq, dot};
}

bool NormalizedImage::normalize(float* x, int n) {
  double sum = 0, sum2 = 0;
  for (int k = 0; k < n; ++k) sum += x[k];
  const double mean = sum / n;
  for (int k = 0; k < n; ++k) sum2 += (x[k] - mean) * (x[k] - mean);
  const double var = sum2 / n;
  if (!(var > 1e-6)) {  // flat (or NaN): no texture to compare
    std::fill(x, x + n, 0.0f);
    return false;
  }
  const float inv = static_cast<float>(1.0 / std::sqrt(var)), m = static_cast<float>(mean);
  for (int k = 0; k < n; ++k) x[k] = (x[k] - m) * inv;
  return true;
}

bool NormalizedImage::warp(const cv::Mat& gray, const Eigen::Matrix2Xd& landmarks, float* x) const {
  sample(gray, landmarks, x);
  if (settings_.photometric_normalization) return normalize(x, pixel_count());
  // Without normalisation a flat texture is still a texture; only NaN input is not.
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
