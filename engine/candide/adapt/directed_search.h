#pragma once
// The directed continuous search of the paper's §4 (the AAM search): Δb = −G† r (Eq. 5),
// try b' = b + μΔb for μ = 1, ½, ¼, … (Eq. 6), accept the first that lowers e, stop when
// none does. G = ∂r/∂b is fixed, estimated once from correct fits (GradientMatrix).
#include <string>
#include <vector>

#include "candide/adapt/adapter.h"

namespace candide {

// G and its pseudo-inverse G† = (GᵀG)⁻¹Gᵀ.
class GradientMatrix {
 public:
  // Numeric differentiation on correct fits: for every parameter, r(b + δ e_i) − r(b − δ e_i)
  // over 2δ for several δ, averaged over the displacements and the training set.
  // `frames[k]` (8-bit grey) is fitted by `fits[k]`.
  static GradientMatrix train(TextureError& error, const std::vector<cv::Mat>& frames,
                              const std::vector<Eigen::VectorXd>& fits);
  const Eigen::MatrixXf& G() const { return G_; }
  const Eigen::MatrixXf& pseudo_inverse() const { return pinv_; }
  bool empty() const { return G_.size() == 0; }
  // The displacements used per parameter (rotations in degrees, translations in pixels,
  // scale as a fraction of s, AUs in unit values).
  static std::vector<double> displacements(int parameter);

  // (Its file is io/gradient_file.h's.)
  void set(const Eigen::MatrixXf& G);

 private:
  Eigen::MatrixXf G_, pinv_;
};

struct DirectedSettings {
  int max_iterations = 30;
  int step_halvings = 5;  // μ = 1, ½, ¼, ⅛, 1/16
};

class DirectedSearch : public Adapter {
 public:
  DirectedSearch(TextureError& error, const GradientMatrix& gradient, DirectedSettings settings = {});
  Method method() const override { return Method::aam; }
  AdaptResult adapt(const AdaptInput& input, const CancelToken* cancel = nullptr) override;

 private:
  TextureError& error_;
  const GradientMatrix& gradient_;
  DirectedSettings settings_;
};

}  // namespace candide
