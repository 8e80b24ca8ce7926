#include "candide/adapt/ibug68_start.h"

#include "candide/model/ibug68_mapping.h"

namespace candide {

const std::vector<double>& ibug68_fit_weights() {
  static const std::vector<double> w = [] {
    std::vector<double> v(kIbug68Count, 1.0);
    for (int k = 0; k <= 16; ++k) v[k] = 0.25;   // jaw contour
    for (int k = 17; k <= 26; ++k) v[k] = 0.5;   // brows
    for (int k = 27; k <= 30; ++k) v[k] = 0.7;   // nose ridge
    for (int k = 31; k <= 35; ++k) v[k] = 1.0;   // nose base
    for (int k = 36; k <= 47; ++k) v[k] = 0.7;   // eyelids …
    for (int k : {36, 39, 42, 45}) v[k] = 1.0;   // … and the eye corners
    for (int k = 48; k <= 59; ++k) v[k] = 0.7;   // outer lips
    for (int k = 60; k <= 67; ++k) v[k] = 0.4;   // inner lips
    return v;
  }();
  return w;
}

const std::vector<double>& ibug68_rotation_weights() {
  static const std::vector<double> w = [] {
    std::vector<double> v = ibug68_fit_weights();
    for (int k = 0; k <= 16; ++k) v[k] = 0;  // the jaw contour, a silhouette
    return v;
  }();
  return w;
}

namespace {
// A Gaussian prior's weight against the points: their noise (in pixels, at the face's scale)
// squared over the spread allowed, so a deviation of one spread costs what one point's noise does.
double pull_for_spread(double scale, double spread) {
  const double noise = kIbug68PointNoise * scale;
  return noise * noise / (spread * spread);
}
}  // namespace

double ibug68_shape_pull(double scale) { return pull_for_spread(scale, kShapeUnitSpread); }

LandmarkPrior ibug68_start_prior(double scale) {
  LandmarkPrior prior;
  prior.pitch_pull = pull_for_spread(scale, kIbug68PitchSpread);
  prior.unit_pull = pull_for_spread(scale, kIbug68UnitSpread);
  return prior;
}

LandmarkFitResult fit_ibug68(const ShapeBasis& basis, const Eigen::Matrix2Xd& points, bool solve_shape) {
  static thread_local Eigen::MatrixXd blend;
  if (blend.cols() != basis.vertex_count()) blend = ibug68_blend_matrix(basis.vertex_count());
  return fit_ibug68(basis, blend, points, solve_shape);
}

LandmarkFitResult fit_ibug68(const ShapeBasis& basis, const Eigen::MatrixXd& blend, const Eigen::Matrix2Xd& points,
                             bool solve_shape) {
  // A first fit without the priors gives the face's scale in pixels, which their weights need;
  // the priors' fit (with σ, when asked) goes on from it.
  const LandmarkFitResult first = fit_blended_landmarks(basis, blend, points, &ibug68_fit_weights());
  const LandmarkPrior prior = ibug68_start_prior(first.b[5]);
  std::optional<ShapeUnitSolve> shape;
  if (solve_shape) {
    shape.emplace();
    shape->pull = ibug68_shape_pull(first.b[5]);
  }
  // The pitch and yaw from the flesh points alone (the jaw contour left out), then every point
  // with that pitch and yaw held: the contour places the rest (roll, scale, the units, σ).
  const LandmarkFitResult turn = fit_blended_landmarks(basis, blend, points, &ibug68_rotation_weights(), first.b, shape, prior);
  LandmarkPrior held = prior;
  held.pitch_pull = held.yaw_pull = pull_for_spread(first.b[5], kIbug68HeldRotation);
  held.pitch_centre = turn.b[0];
  held.yaw_centre = turn.b[1];
  return fit_blended_landmarks(basis, blend, points, &ibug68_fit_weights(), turn.b, shape, held);
}

Fit fit_from_ibug68(const ShapeBasis& basis, const Eigen::Matrix2Xd& points, bool solve_shape) {
  const LandmarkFitResult r = fit_ibug68(basis, points, solve_shape);
  if (!solve_shape || r.sigma.size() == 0) return parameters_to_fit(r.b, basis);
  ShapeBasis shaped = basis;
  shaped.set_shape_parameters(r.sigma);
  return parameters_to_fit(r.b, shaped);
}

}  // namespace candide
