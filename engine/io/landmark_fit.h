#pragma once
// An initial fit from landmarks: the pose and animation units whose projected vertices come
// closest, in the least-squares sense, to given image points — the 113 Candide vertices, or
// the 68 iBUG points through the blends of io/ibug68_mapping.h, from a .pts or an LJSON file.
// The GUI reuses it for dragging vertices: pinned vertices get weight, the others 0.
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "geometry/fit.h"
#include "model/shape_basis.h"

namespace candide {

struct LandmarkFitResult {
  Eigen::VectorXd b;           // [θx θy θz tx ty s α…] for the basis' free units
  double initial_rms = 0;      // weighted RMS distance in pixels at the start …
  double rms = 0;              // … and at the end
  int iterations = 0;
};

// Minimises Σ_i w_i ‖p_i(b) − target_i‖² over b by Levenberg–Marquardt on the analytic
// Jacobian (projection_jacobian), keeping each α_j inside basis.range(j) (a bound that is
// active drops out of the step). Without `start`, the pose starts from a linear estimate:
// the affine camera that best maps the base shape's 3D vertices to the targets (Eq. 2's M,
// by linear least squares), made a weak-perspective pose by pose_from_camera_matrix, α = 0.
// `weights`: one per vertex, ≥ 0 (0 ignores the vertex); null means all 1. Without `start`
// at least four vertices must have weight. Throws InputError for a wrong point count,
// invalid weights, or targets that are not finite.
LandmarkFitResult fit_landmarks(const ShapeBasis& basis, const Eigen::Matrix2Xd& target,
                                const std::vector<double>* weights = nullptr,
                                std::optional<Eigen::VectorXd> start = {});

// The same for landmarks that are blends of vertices: target column k is matched by
// Σ_i blend(k, i)·p_i(b) (blend: m×n, n the model's vertices; weights one per landmark).
// Exact for any blend, since the projection is affine. Throws InputError like fit_landmarks.
LandmarkFitResult fit_blended_landmarks(const ShapeBasis& basis, const Eigen::MatrixXd& blend,
                                        const Eigen::Matrix2Xd& target, const std::vector<double>* weights = nullptr,
                                        std::optional<Eigen::VectorXd> start = {});

// fit_landmarks(…).b.
Eigen::VectorXd fit_parameters_to_landmarks(const ShapeBasis& basis, const Eigen::Matrix2Xd& target,
                                            const std::vector<double>* weights = nullptr,
                                            std::optional<Eigen::VectorXd> start = {});

// The points of a landmark file — LJSON when the name ends in .ljson, else .pts — checked to
// be either one per model vertex or the 68 iBUG points; any other count is one sentence
// naming the file ("… has 67 points; expected 113 (Candide-3) or 68 (iBUG).").
Eigen::Matrix2Xd read_face_landmarks(const std::string& path, int vertex_count);

// Reads such a file and fits it: 113 points as the vertices, 68 as the iBUG points.
Fit fit_from_landmark_file(const ShapeBasis& basis, const std::string& path);

}  // namespace candide
