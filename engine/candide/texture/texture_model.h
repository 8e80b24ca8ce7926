#pragma once
// The PCA texture model (paper §2.3, Eq. 3): x ≈ x̄ + X ξ with orthonormal modes X. Trained
// from normalised textures of correct fits; with one training texture it is the mean alone
// (template matching), which is how a new sequence starts.
#include <Eigen/Core>
#include <vector>

#include "candide/texture/normalized_image.h"

namespace candide {

class TextureModel {
 public:
  TextureModel() = default;

  // Keeps the fewest modes whose variance reaches `variance_fraction` of the total (and at
  // most max_modes). Needs at least one sample; all samples must have the same length.
  static TextureModel train(const std::vector<Eigen::VectorXf>& samples, double variance_fraction = 0.95,
                            int max_modes = 50);

  int size() const { return static_cast<int>(mean_.size()); }
  int mode_count() const { return static_cast<int>(modes_.cols()); }
  const Eigen::VectorXf& mean() const { return mean_; }
  const Eigen::MatrixXf& modes() const { return modes_; }  // X, size()×mode_count()
  const Eigen::VectorXf& eigenvalues() const { return eigenvalues_; }
  double variance_kept() const { return variance_kept_; }  // fraction in [0, 1]
  int training_size() const { return training_size_; }

  // x̂ = x̄ + X Xᵀ (x − x̄). Writes nothing but xhat, so threads may share one model: the
  // mode coefficients ξ = Xᵀ(x − x̄) live on the call's stack (up to kStackModes modes, which
  // training's default max_modes stays under; a larger loaded model takes them from the heap).
  void reconstruct(const Eigen::VectorXf& x, Eigen::VectorXf& xhat) const;
  static constexpr int kStackModes = 64;
  // e = ‖x − x̂‖² (Eq. 4); `residual` receives r = x − x̂ when given.
  double residual_error(const Eigen::VectorXf& x, Eigen::VectorXf* residual = nullptr) const;

  // The settings of the normalised image it was trained on travel with it.
  TextureSettings settings;

  // A model from its parts (the file reader's way in; io/texture_model_file.h): `modes` is
  // mean.size()×k, `eigenvalues` k long. Throws InputError when the sizes disagree.
  static TextureModel from_parts(const TextureSettings& settings, Eigen::VectorXf mean, Eigen::MatrixXf modes,
                                 Eigen::VectorXf eigenvalues, double variance_kept, int training_size);

 private:
  Eigen::VectorXf mean_;
  Eigen::MatrixXf modes_;
  Eigen::VectorXf eigenvalues_;
  double variance_kept_ = 1.0;
  int training_size_ = 0;
};

}  // namespace candide
