#pragma once
// A fit (engine/README.md, "The parameter vector"): the pose and the animation units of one frame,
// plus the sequence's shape units. `FitParameters` is the paper's b = [θx θy θz tx ty s α₁…α_k] for
// the free units of a ShapeBasis; adapters work on it.
#include <Eigen/Core>
#include <map>
#include <string>

#include "candide/geometry/pose.h"
#include "candide/model/shape_basis.h"

namespace candide {

struct Fit {
  Pose pose;
  std::map<std::string, double> au;  // unit name → value (only the units that were set)
  std::map<std::string, double> su;
};

// b from a fit: the free units' values (0 where the fit does not name them).
Eigen::VectorXd fit_to_parameters(const Fit& fit, const ShapeBasis& basis);

// A fit a person gave (--init): every animation unit it names must be a free unit of this
// run (a value for another would be dropped without a word), named once (not by its name
// and by its code with two values), and inside the range the model keeps it in
// (default_unit_range). Throws InputError with the sentence, without the file's name.
void check_given_units(const Fit& fit, const ShapeBasis& basis);

// A fit from b; `su` comes from the basis' σ. Units are keyed by their model names.
Fit parameters_to_fit(const Eigen::VectorXd& b, const ShapeBasis& basis);

// σ in model order from a fit's `su` map (units named by code, name or label).
Eigen::VectorXd shape_parameters_of(const Fit& fit, const Model& model);
// The same for σ read from the file `path` (a project's): a unit the model lacks is one
// sentence naming that file.
Eigen::VectorXd shape_parameters_of(const std::map<std::string, double>& su, const Model& model, const std::string& path);

// Pose part of b.
Pose pose_of(const Eigen::VectorXd& b);
void set_pose(Eigen::VectorXd& b, const Pose& p);

// The deformed shape and its image points for b.
Eigen::Matrix2Xd project_parameters(const Eigen::VectorXd& b, const ShapeBasis& basis);

// A frontal fit that places the mean shape in the box (x, y, w, h): the model's vertex
// extent maps to the box width, centred. Used from a face detection.
Fit fit_from_box(const Model& model, double x, double y, double w, double h);

}  // namespace candide
