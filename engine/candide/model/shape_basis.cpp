#include "candide/model/shape_basis.h"

#include "candide/util/input_error.h"

namespace candide {

UnitRange default_unit_range(const DeformationUnit& unit) {
  struct Entry { const char* code; UnitRange range; };
  static const Entry table[] = {
      {"AUV11", {-0.2, 1.0}},  // jaw drop: closing past rest pushes the chin into the lip
      {"AUV2", {-0.6, 1.0}},   // lip stretcher
      {"AUV14", {-0.6, 1.0}},  // lip corner depressor
      {"AUV0", {-0.6, 1.0}},   // upper lip raiser
      {"AUV3", {-0.6, 0.5}},   // brow lowerer folds the brow beyond +0.5
      {"AUV5", {-0.6, 1.0}},   // outer brow raiser
  };
  for (const auto& e : table)
    if (same_unit_name(unit.code, e.code)) return e.range;
  return {};
}

ShapeBasis::ShapeBasis(const Model& model, const std::vector<std::string>& free_units) : model_(&model) {
  const int n3 = static_cast<int>(model.mean.size());
  A_.resize(n3, static_cast<int>(free_units.size()));
  for (size_t j = 0; j < free_units.size(); ++j) {
    auto idx = model.find_animation_unit(free_units[j]);
    if (!idx)
      throw InputError("The model " + (model.source.empty() ? "" : "'" + model.source + "' ") +
                       "has no animation unit named '" + free_units[j] + "'.");
    for (int k : indices_)
      if (k == *idx) throw InputError("The animation unit '" + free_units[j] + "' is listed twice.");
    const DeformationUnit& u = model.animation_units[*idx];
    indices_.push_back(*idx);
    codes_.push_back(u.code.empty() ? u.name : u.code);
    ranges_.push_back(default_unit_range(u));
    A_.col(static_cast<int>(j)) = u.delta;
  }
  S_.resize(n3, static_cast<int>(model.shape_units.size()));
  for (size_t j = 0; j < model.shape_units.size(); ++j) S_.col(static_cast<int>(j)) = model.shape_units[j].delta;
  sigma_ = Eigen::VectorXd::Zero(S_.cols());
  base_ = model.mean;
}

void ShapeBasis::set_shape_parameters(const Eigen::VectorXd& sigma) {
  if (sigma.size() != S_.cols())
    throw InputError("Expected " + std::to_string(S_.cols()) + " shape parameters, got " +
                     std::to_string(sigma.size()) + ".");
  sigma_ = sigma;
  base_ = model_->mean + S_ * sigma_;
}

void ShapeBasis::shape_into(const Eigen::VectorXd& alpha, Eigen::VectorXd& out) const {
  out.noalias() = A_ * alpha;
  out += base_;
}

Eigen::VectorXd ShapeBasis::shape(const Eigen::VectorXd& alpha) const {
  Eigen::VectorXd g;
  shape_into(alpha, g);
  return g;
}

}  // namespace candide
