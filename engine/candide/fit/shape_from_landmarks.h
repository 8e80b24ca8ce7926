#pragma once
// The person's shape units σ from landmarks of one or many frames: one σ for all of them,
// a pose and animation units per frame (Eq. 1's g = ḡ + Sσ + Aα, projected by Eq. 2's
// weak perspective). A person's proportions do not change through a video, so every frame's
// residuals constrain the same σ; a turned head shows the depth units (e.g. "Nose
// z-extension") that a frontal one cannot, and noise averages out over the frames.
//
// Minimises   Σ_f Σ_k w_fk ‖l_k(b_f, σ) − target_fk‖²  +  μ ‖σ_U − σ0_U‖²
// over σ_U (the solved units U) and every frame's b_f = [θx θy θz tx ty s α…], by
// Levenberg–Marquardt on the stacked residuals with the analytic Jacobian
// (geometry/projection.h). The normal equations have an arrow shape — each frame's b_f
// couples only to σ — so a step is solved by eliminating the frame blocks (a Schur
// complement onto σ): linear in K, not cubic. μ‖σ − σ0‖² is a weak prior (in pixels² per
// unit², far below what the points weigh: a unit the points see moves them by tens of
// pixels per unit) that keeps a unit the points barely see from drifting along a flat
// direction to its bound; its pull fades as frames are added, since it is counted once.
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "candide/fit/landmark_fit.h"
#include "candide/model/shape_basis.h"

namespace candide {

// One frame's landmarks.
struct LandmarkFrame {
  Eigen::Matrix2Xd points;               // 2×m image points in pixels (a point of weight 0 may be NaN)
  std::vector<double> weights;           // m values ≥ 0; empty: all 1
  std::optional<Eigen::VectorXd> start;  // b to start from (6 + free AUs); none: a linear start (Eq. 2 by least squares)
};

struct ShapeFitSettings {
  // m×n blend: landmark k is Σ_i blend(k, i)·vertex_i (e.g. ibug68_blend_matrix); none: the
  // landmarks are the n model vertices themselves.
  std::optional<Eigen::MatrixXd> blend;
  // The shape units solved (indices into model.shape_units); empty: every unit whose
  // displacement moves at least one landmark (shape_units_seen). The others keep the prior.
  std::vector<int> units;
  double lo = -1.0, hi = 1.0;            // the bound of every solved σ_j
  double pull = 1.0;                     // μ, pixels² per unit²
  std::optional<Eigen::VectorXd> prior;  // σ0 (all model units); none: the basis' σ
  // A prior on every frame's pitch, yaw and AUs (LandmarkPrior: e.g. the landmark start's,
  // adapt/ibug68_start.h), each frame's own start fitted under it too; none: no such prior.
  std::optional<LandmarkPrior> frame_prior;
  int max_iterations = 200;
};

struct ShapeFitResult {
  Eigen::VectorXd sigma;               // all model shape units (the unsolved ones at the prior)
  std::vector<Eigen::VectorXd> b;      // per frame, over the basis' free units
  std::vector<double> frame_rms;       // per frame: weighted RMS landmark distance in pixels
  double rms = 0;                      // over all frames (prior excluded)
  int iterations = 0;
  std::vector<int> solved_units;       // U
  std::vector<int> units_at_bound;     // solved units that ended at lo or hi (worth a warning)
};

// Throws InputError for no frames, a frame whose point count is not the blend's (or the
// vertex count), weights that are not finite numbers ≥ 0, a weighted point that is not
// finite, a frame with fewer than four weighted points, a bad range/pull/prior, or a start
// of the wrong size. `basis` is left as it was: apply result.sigma to it.
ShapeFitResult fit_shape_to_frames(const ShapeBasis& basis, const std::vector<LandmarkFrame>& frames,
                                   const ShapeFitSettings& settings = {});

// The shape units that move at least one landmark (by more than 1e-9 model units in 3D):
// with the 68 iBUG points, all units but "Cheeks z" (its vertices 27/60 are not among the
// points). A unit that moves them only in depth ("Nose z-extension") is seen only in frames
// with the head turned. `blend` null: the landmarks are the vertices (every unit is seen).
std::vector<int> shape_units_seen(const ShapeBasis& basis, const Eigen::MatrixXd* blend);

// The shape units that move vertices in depth only ("Cheeks z", "Nose z-extension" in
// Candide-3): a frontal view cannot see them, so from one such view they keep their prior.
std::vector<int> depth_only_shape_units(const Model& model);

}  // namespace candide
