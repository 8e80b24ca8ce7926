#include "candide/geometry/fit.h"

#include <algorithm>
#include <cstdio>
#include <map>

#include "candide/geometry/projection.h"
#include "candide/util/input_error.h"

namespace candide {

Pose pose_of(const Eigen::VectorXd& b) { return Pose{b[0], b[1], b[2], b[3], b[4], b[5]}; }

void set_pose(Eigen::VectorXd& b, const Pose& p) {
  b[0] = p.rx; b[1] = p.ry; b[2] = p.rz; b[3] = p.tx; b[4] = p.ty; b[5] = p.scale;
}

Eigen::VectorXd fit_to_parameters(const Fit& fit, const ShapeBasis& basis) {
  Eigen::VectorXd b = Eigen::VectorXd::Zero(kPoseParams + basis.free_count());
  set_pose(b, fit.pose);
  const Model& model = basis.model();
  for (const auto& [key, value] : fit.au) {
    auto idx = model.find_animation_unit(key);
    if (!idx) throw InputError("The fit names an animation unit '" + key + "' that the model does not have.");
    for (int j = 0; j < basis.free_count(); ++j)
      if (basis.unit_indices()[j] == *idx) b[kPoseParams + j] = value;
  }
  return b;
}

void check_given_units(const Fit& fit, const ShapeBasis& basis) {
  const Model& model = basis.model();
  std::map<int, std::string> named;  // model unit index → the key that named it
  for (const auto& [key, value] : fit.au) {
    const auto idx = model.find_animation_unit(key);
    if (!idx) throw InputError("The fit names an animation unit '" + key + "' that the model does not have.");
    if (auto [at, fresh] = named.emplace(*idx, key); !fresh)
      throw InputError("The fit gives the animation unit '" + model.animation_units[*idx].name + "' twice, as '" +
                       at->second + "' and as '" + key + "'; keep one.");
    const auto& free = basis.unit_indices();
    const auto j = std::find(free.begin(), free.end(), *idx);
    if (j == free.end()) {
      if (value == 0) continue;  // a unit at rest changes nothing
      throw InputError("The fit gives the animation unit '" + key +
                       "', which is not free in this run; free it with --au or leave it out.");
    }
    const UnitRange r = default_unit_range(model.animation_units[*idx]);
    if (value < r.lo || value > r.hi) {
      char text[160];
      std::snprintf(text, sizeof text, "The fit gives the animation unit '%s' the value %g, outside its range [%g, %g].",
                    key.c_str(), value, r.lo, r.hi);
      throw InputError(text);
    }
  }
}

Fit parameters_to_fit(const Eigen::VectorXd& b, const ShapeBasis& basis) {
  Fit fit;
  fit.pose = pose_of(b);
  const Model& model = basis.model();
  for (int j = 0; j < basis.free_count(); ++j)
    fit.au[model.animation_units[basis.unit_indices()[j]].name] = b[kPoseParams + j];
  const Eigen::VectorXd& sigma = basis.shape_parameters();
  for (int j = 0; j < sigma.size(); ++j)
    if (sigma[j] != 0) fit.su[model.shape_units[j].name] = sigma[j];
  return fit;
}

namespace {
// σ from unit names; `unknown` is the sentence for a name the model lacks.
template <class UnknownUnit>
Eigen::VectorXd sigma_from_names(const std::map<std::string, double>& su, const Model& model, UnknownUnit unknown) {
  Eigen::VectorXd sigma = Eigen::VectorXd::Zero(static_cast<int>(model.shape_units.size()));
  for (const auto& [key, value] : su) {
    auto idx = model.find_shape_unit(key);
    if (!idx) throw InputError(unknown(key));
    sigma[*idx] = value;
  }
  return sigma;
}
}  // namespace

Eigen::VectorXd shape_parameters_of(const Fit& fit, const Model& model) {
  return sigma_from_names(fit.su, model, [](const std::string& key) {
    return "The fit names a shape unit '" + key + "' that the model does not have.";
  });
}

Eigen::VectorXd shape_parameters_of(const std::map<std::string, double>& su, const Model& model, const std::string& path) {
  return sigma_from_names(su, model, [&](const std::string& key) {
    return "In '" + path + "', σ names a shape unit '" + key + "' that is not one of the model's " +
           std::to_string(model.shape_units.size()) + " shape units.";
  });
}

Eigen::Matrix2Xd project_parameters(const Eigen::VectorXd& b, const ShapeBasis& basis) {
  return project(pose_of(b), basis.shape(b.tail(basis.free_count())));
}

Fit fit_from_box(const Model& model, double x, double y, double w, double h) {
  Eigen::Map<const Eigen::Matrix3Xd> P(model.mean.data(), 3, model.vertex_count());
  const double xmin = P.row(0).minCoeff(), xmax = P.row(0).maxCoeff();
  const double ymin = P.row(1).minCoeff(), ymax = P.row(1).maxCoeff();
  Fit fit;
  fit.pose.scale = w / (xmax - xmin);
  fit.pose.tx = x + 0.5 * w - fit.pose.scale * 0.5 * (xmin + xmax);
  // Image y grows down: the model's vertical centre goes to the box centre.
  fit.pose.ty = y + 0.5 * h + fit.pose.scale * 0.5 * (ymin + ymax);
  return fit;
}

}  // namespace candide
