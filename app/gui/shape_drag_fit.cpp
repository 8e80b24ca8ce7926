#include "gui/shape_drag_fit.h"

#include "fit/landmark_fit.h"

namespace candide::gui {

namespace {
// The weak pull of σ toward where the drag started (pixels² per unit²): far below what a
// dragged vertex weighs, but it keeps the units the image cannot see (depth units such as
// "Cheeks z" in a frontal view) from drifting to a bound on a flat direction.
constexpr double kSigmaPull = 1.0;
}  // namespace

ShapeDragFit fit_landmarks_with_shape(const ShapeBasis& basis, const Eigen::Matrix2Xd& target,
                                      const std::vector<double>& weights, const Eigen::VectorXd& start_b) {
  const ShapeUnitSolve shape{kShapeUnitLo, kShapeUnitHi, kSigmaPull};
  const LandmarkFitResult r = fit_landmarks(basis, target, &weights, start_b, shape);
  return {r.b, r.sigma, r.rms};
}

}  // namespace candide::gui
