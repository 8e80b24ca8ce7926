#include "texture/texture_error.h"

#include "geometry/fit.h"
#include "geometry/projection.h"
#include "util/input_error.h"

namespace candide {

const char* to_string(ErrorKind k) { return k == ErrorKind::pca ? "pca" : "previous"; }

TextureError::TextureError(const ShapeBasis& basis, const NormalizedImage& image, const TextureModel& model)
    : basis_(basis), image_(image), model_(model) {
  if (model.size() != image.pixel_count())
    throw InputError("The texture model has " + std::to_string(model.size()) + " pixels but the normalised image " +
                     std::to_string(image.pixel_count()) + "; it was trained with other settings.");
  reference_ = model.mean();
}

void TextureError::set_frame(const cv::Mat& gray) { frame_ = &gray; }

void TextureError::set_reference(const Eigen::VectorXf& previous_reconstruction) {
  reference_ = previous_reconstruction;
}

bool TextureError::texture(const Eigen::VectorXd& b, Eigen::VectorXf& x) const {
  CV_Assert(frame_ != nullptr);
  basis_.shape_into(b.tail(basis_.free_count()), g_);
  project(pose_of(b), g_, points_);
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
  const bool ok = texture(b, x_);
  // With unit-variance textures ‖x − y‖² = 2N(1 − ρ); 4N is the worst possible (ρ = −1).
  if (!ok && image_.settings().photometric_normalization) return 4.0 * x_.size();
  if (kind_ == ErrorKind::previous) return (x_ - reference_).squaredNorm();  // Eq. 7
  model_.reconstruct(x_, xhat_);
  return (x_ - xhat_).squaredNorm();  // Eq. 4
}

}  // namespace candide
