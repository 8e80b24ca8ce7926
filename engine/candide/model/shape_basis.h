#pragma once
// ShapeBasis: Eq. 1 restricted to the units a fit leaves free. g = (ḡ + Sσ) + A α, with the
// sequence's σ folded into the base once and the free animation units as a dense 3n×k
// matrix, so a shape is one small matrix-vector product.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "candide/model/model.h"

namespace candide {

struct UnitRange {
  double lo = -1.0;
  double hi = 1.0;
};

class ShapeBasis {
 public:
  // `free_units`: codes or names of the animation units a fit varies. Throws InputError
  // naming an unknown unit.
  ShapeBasis(const Model& model, const std::vector<std::string>& free_units);

  // σ: one value per model shape unit (all of them, in model order).
  void set_shape_parameters(const Eigen::VectorXd& sigma);
  const Eigen::VectorXd& shape_parameters() const { return sigma_; }

  int free_count() const { return static_cast<int>(A_.cols()); }
  int vertex_count() const { return static_cast<int>(base_.size() / 3); }
  const Eigen::MatrixXd& animation_basis() const { return A_; }  // A, 3n×k
  const Eigen::MatrixXd& shape_basis() const { return S_; }      // S, 3n×m (all SUs)
  const Eigen::VectorXd& base() const { return base_; }          // ḡ + Sσ

  const std::vector<int>& unit_indices() const { return indices_; }  // into model.animation_units
  const std::vector<std::string>& unit_codes() const { return codes_; }
  const UnitRange& range(int j) const { return ranges_[j]; }

  // g = ḡ + Sσ + Aα (Eq. 1); `out` must not alias alpha.
  void shape_into(const Eigen::VectorXd& alpha, Eigen::VectorXd& out) const;
  Eigen::VectorXd shape(const Eigen::VectorXd& alpha) const;

  const Model& model() const { return *model_; }

 private:
  const Model* model_;
  Eigen::MatrixXd A_, S_;
  Eigen::VectorXd sigma_, base_;
  std::vector<int> indices_;
  std::vector<std::string> codes_;
  std::vector<UnitRange> ranges_;
};

// The range a fit keeps an animation unit in. Some units fold the mesh past a point (the brow
// lowerer beyond about +0.5; engine/README.md, "The parameter vector"), so each has limits chosen
// by looking at the rendered mesh; units not listed get [-1, 1].
UnitRange default_unit_range(const DeformationUnit& unit);

}  // namespace candide
