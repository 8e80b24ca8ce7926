#include "candide/texture/texture_error.h"

#include <algorithm>
#include <cmath>

#include "candide/geometry/fit.h"
#include "candide/geometry/projection.h"
#include "candide/util/input_error.h"

namespace candide {

const char* to_string(ErrorKind k) { return k == ErrorKind::pca ? "pca" : "previous"; }

ErrorKind error_kind_from_string(const std::string& s) {
  for (ErrorKind k : {ErrorKind::pca, ErrorKind::previous})
    if (s == to_string(k)) return k;
  throw InputError("'" + s.substr(0, 40) + "' is not an error function (pca or previous).");
}

TextureError::TextureError(const ShapeBasis& basis, const NormalizedImage& image, const TextureModel& model)
    : basis_(basis), image_(image), model_(model) {
  if (model.size() != image.pixel_count())
    throw InputError("The texture model has " + std::to_string(model.size()) + " pixels but the normalised image " +
                     std::to_string(image.pixel_count()) + "; it was trained with other settings.");
  set_reference(model.mean());
}

void TextureError::set_frame(const cv::Mat& gray) { frame_ = &gray; }

void TextureError::set_reference(const Eigen::VectorXf& previous_reconstruction) {
  if (previous_reconstruction.size() != image_.pixel_count())
    throw InputError("The reference texture does not match the normalised image.");
  reference_ = previous_reconstruction;
  reference_sum_ = reference_.cast<double>().sum();
  reference_sq_ = reference_.cast<double>().squaredNorm();
}

void TextureError::shape_and_project(const Eigen::VectorXd& b) const {
  const int k = basis_.free_count();
  if (last_alpha_.size() != k || last_alpha_ != b.tail(k)) {
    last_alpha_ = b.tail(k);
    basis_.shape_into(last_alpha_, g_);
  }
  project(pose_of(b), g_, points_);
}

bool TextureError::texture(const Eigen::VectorXd& b, Eigen::VectorXf& x) const {
  CV_Assert(frame_ != nullptr);
  shape_and_project(b);
  return image_.warp(*frame_, points_, x);
}

double TextureError::residual(const Eigen::VectorXd& b, Eigen::VectorXf& r) const {
  texture(b, x_);
  model_.reconstruct(x_, xhat_);
  r = x_ - xhat_;
  return r.squaredNorm();
}

double TextureError::operator()(const Eigen::VectorXd& b) {
  ++evaluations_;
  if (kind_ == ErrorKind::previous) {
    // Eq. 7 without storing x: with x = (s − m)/σ over N samples, ‖x − r‖² =
    // Σx² − 2Σx·r + Σr², where Σx² = N and Σx·r = (Σs·r − m·Σr)/σ.
    CV_Assert(frame_ != nullptr);
    shape_and_project(b);
    const auto sums = image_.sample_sums(*frame_, points_, reference_.data());
    const double n = image_.pixel_count();
    if (!image_.settings().photometric_normalization) return sums.sum_sq - 2 * sums.dot + reference_sq_;
    const double mean = sums.sum / n, var = sums.sum_sq / n - mean * mean;
    if (!(var > 1e-6)) return 4.0 * n;  // flat: as bad as an anti-correlated texture
    const double xr = (sums.dot - mean * reference_sum_) / std::sqrt(var);
    return std::max(0.0, n - 2 * xr + reference_sq_);
  }
  const bool ok = texture(b, x_);
  // With unit-variance textures ‖x − y‖² = 2N(1 − ρ); 4N is the worst possible (ρ = −1).
  if (!ok && image_.settings().photometric_normalization) return 4.0 * x_.size();
  model_.reconstruct(x_, xhat_);
  return (x_ - xhat_).squaredNorm();  // Eq. 4
}

}  // namespace candide
