#pragma once
// The error functions a fit is scored by, each evaluation counted (the counts are results):
//   Eq. 4  e(b) = ‖x(b) − x̂(b)‖²      (PCA residual)
//   Eq. 7  e(b) = ‖x(b) − x̂_{f−1}‖²   (distance to the previous frame's reconstruction)
#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <string>

#include "candide/model/shape_basis.h"
#include "candide/texture/normalized_image.h"
#include "candide/texture/texture_model.h"

namespace candide {

enum class ErrorKind { pca /* Eq. 4 */, previous /* Eq. 7 */ };
const char* to_string(ErrorKind k);
// "pca" or "previous"; throws InputError for any other word.
ErrorKind error_kind_from_string(const std::string& s);

class TextureError {
 public:
  TextureError(const ShapeBasis& basis, const NormalizedImage& image, const TextureModel& model);

  // The frame the next evaluations sample (8-bit grey; kept by reference, not copied).
  void set_frame(const cv::Mat& gray);
  // x̂_{f−1}: the reference for Eq. 7.
  void set_reference(const Eigen::VectorXf& previous_reconstruction);
  void set_kind(ErrorKind kind) { kind_ = kind; }
  ErrorKind kind() const { return kind_; }

  // e(b) for b = [θx θy θz tx ty s α…]; counts one evaluation. A flat texture (nothing to
  // compare) scores as badly as an anti-correlated one, so no search prefers it.
  double operator()(const Eigen::VectorXd& b);

  // x(b) and r(b) = x − x̂ (Eq. 4's residual, used by the AAM); not counted.
  bool texture(const Eigen::VectorXd& b, Eigen::VectorXf& x) const;
  double residual(const Eigen::VectorXd& b, Eigen::VectorXf& r) const;
  // The same as an evaluation of Eq. 4 that also returns r; counted.
  double counted_residual(const Eigen::VectorXd& b, Eigen::VectorXf& r) {
    ++evaluations_;
    return residual(b, r);
  }

  long evaluations() const { return evaluations_; }
  void reset_count() { evaluations_ = 0; }

  const ShapeBasis& basis() const { return basis_; }
  const NormalizedImage& image() const { return image_; }
  const TextureModel& model() const { return model_; }

 private:
  const ShapeBasis& basis_;
  const NormalizedImage& image_;
  const TextureModel& model_;
  const cv::Mat* frame_ = nullptr;
  Eigen::VectorXf reference_;
  ErrorKind kind_ = ErrorKind::pca;
  long evaluations_ = 0;
  // Scratch, so an evaluation allocates nothing.
  mutable Eigen::VectorXd g_;
  mutable Eigen::Matrix2Xd points_;
  mutable Eigen::VectorXf x_, xhat_;
  // Eq. 7 in one pass: Σr and ‖r‖² of the reference, computed when it is set.
  double reference_sum_ = 0, reference_sq_ = 0;
  // The shape of the last evaluated α: pose-only candidates (half of a search's) reuse it.
  mutable Eigen::VectorXd last_alpha_;
  void shape_and_project(const Eigen::VectorXd& b) const;
};

}  // namespace candide
