#pragma once
// An initial fit from landmarks: the pose and animation units whose projected vertices come
// closest, in the least-squares sense, to given image points — the 113 Candide vertices, or
// the 68 iBUG points through the blends of model/ibug68_mapping.h (a file's points are read and
// checked by io/landmark_file.h).
// The GUI reuses it for dragging vertices: pinned vertices get weight, the others 0, and with
// "shape" unlocked the same solver also fits the shape units.
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "candide/geometry/fit.h"
#include "candide/model/shape_basis.h"

namespace candide {

struct LandmarkFitResult {
  Eigen::VectorXd b;           // [θx θy θz tx ty s α…] for the basis' free units
  Eigen::VectorXd sigma;       // with ShapeUnitSolve: σ, one value per model shape unit; else empty
  double initial_rms = 0;      // weighted RMS distance in pixels at the start …
  double rms = 0;              // … and at the end (√(cost / Σw), a shape pull included)
  int iterations = 0;
};

// Asks a landmark fit to solve the shape units σ too (Eq. 1's S σ, the person's proportions),
// not only the pose and the free animation units. The cost gains a weak pull toward the
// basis' own σ₀, μ‖σ − σ₀‖²: far below what a weighted point weighs (μ is in pixels² per
// unit²), but it keeps the units the points cannot see (depth units such as "Cheeks z" in a
// frontal view) from drifting along a flat direction to a bound.
struct ShapeUnitSolve {
  double lo = -1.0, hi = 1.0;  // the range every σ_j is kept in
  double pull = 1.0;           // μ
};

// A Gaussian prior about the upright, frontal, neutral face: the cost gains μx (θx − cx)² +
// μy (θy − cy)² (pitch and yaw in degrees, μ in pixels² per degree²; the centre c is 0, the
// upright view, unless a fit holds a rotation found before) and μα ‖α‖² (the free animation
// units). A single view's 2D points pin the pitch of a near-frontal face only weakly against
// the person's proportions (a short nose reads as a head tipped back, a short chin as a
// closed jaw), and the shape units carry a prior while these had none, so every proportion
// the shape units did not take went into the pose and the units.
struct LandmarkPrior {
  double pitch_pull = 0;  // μx
  double yaw_pull = 0;    // μy
  double unit_pull = 0;   // μα
  double pitch_centre = 0, yaw_centre = 0;  // cx, cy (degrees)
};

// Minimises Σ_i w_i ‖p_i(b) − target_i‖² over b by Levenberg–Marquardt on the analytic
// Jacobian (projection_jacobian), keeping each α_j inside basis.range(j) (a bound that is
// active drops out of the step). Without `start`, the pose starts from a linear estimate:
// the affine camera that best maps the base shape's 3D vertices to the targets (Eq. 2's M,
// by linear least squares), made a weak-perspective pose by pose_from_camera_matrix, α = 0.
// With `shape`, σ is solved as well, from the basis' σ, with the Jacobian's deformation
// columns [A | S] (the basis itself is left as it was: apply result.sigma to it).
// `weights`: one per vertex, ≥ 0 (0 ignores the vertex); null means all 1. Without `start`
// at least four vertices must have weight. Throws InputError for a wrong point count,
// invalid weights, or targets that are not finite.
// `prior`: a prior on pitch, yaw and the AUs (see LandmarkPrior).
LandmarkFitResult fit_landmarks(const ShapeBasis& basis, const Eigen::Matrix2Xd& target,
                                const std::vector<double>* weights = nullptr,
                                std::optional<Eigen::VectorXd> start = {},
                                std::optional<ShapeUnitSolve> shape = {},
                                std::optional<LandmarkPrior> prior = {});

// The same for landmarks that are blends of vertices: target column k is matched by
// Σ_i blend(k, i)·p_i(b) (blend: m×n, n the model's vertices; weights one per landmark).
// Exact for any blend, since the projection is affine. Throws InputError like fit_landmarks.
LandmarkFitResult fit_blended_landmarks(const ShapeBasis& basis, const Eigen::MatrixXd& blend,
                                        const Eigen::Matrix2Xd& target, const std::vector<double>* weights = nullptr,
                                        std::optional<Eigen::VectorXd> start = {},
                                        std::optional<ShapeUnitSolve> shape = {},
                                        std::optional<LandmarkPrior> prior = {});

// fit_landmarks(…).b.
Eigen::VectorXd fit_parameters_to_landmarks(const ShapeBasis& basis, const Eigen::Matrix2Xd& target,
                                            const std::vector<double>* weights = nullptr,
                                            std::optional<Eigen::VectorXd> start = {});

}  // namespace candide
