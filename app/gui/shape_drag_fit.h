#pragma once
// Dragging a vertex with "shape" unlocked: the least squares over the pinned vertices then
// also moves the shape units σ (Eq. 1's S σ), not only the pose and the free animation
// units, so a person can fit a face whose proportions the mean Candide shape lacks. σ is
// project-wide (one person per video), so the caller applies it to every frame. The solver
// is the landmark fit's (engine/fit/landmark_fit.h); this file holds the GUI's settings for it.
#include <Eigen/Core>
#include <vector>

#include "model/shape_basis.h"

namespace candide::gui {

struct ShapeDragFit {
  Eigen::VectorXd b;      // [θx θy θz tx ty s α…] for the basis' free units
  Eigen::VectorXd sigma;  // one value per model shape unit, each in kShapeUnitRange
  double rms = 0;         // √(cost / Σw), the pull on σ included; pixels
};

// The range the GUI keeps each shape unit in (its sliders span the same).
inline constexpr double kShapeUnitLo = -1.0, kShapeUnitHi = 1.0;

// Minimises Σ_i w_i ‖p_i(b, σ) − target_i‖² + μ‖σ − σ_start‖² (μ small, see the .cpp) over
// b and σ together: fit_landmarks with a ShapeUnitSolve, from `start_b` and the basis' own
// σ. `weights` has one value ≥ 0 per vertex.
ShapeDragFit fit_landmarks_with_shape(const ShapeBasis& basis, const Eigen::Matrix2Xd& target,
                                      const std::vector<double>& weights, const Eigen::VectorXd& start_b);

}  // namespace candide::gui
