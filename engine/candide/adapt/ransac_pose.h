#pragma once
// Weak-perspective head pose from 2D–3D matches by RANSAC (paper §5.2, after Fischler and
// Bolles [6]): the minimal affine camera from 4 matches (the paper's 2×4 M, Eq. 2),
// orthonormalised to a rotation and a scale, scored by reprojection distance, and the best
// hypotheses refit on their inliers by Gauss–Newton on the pose itself.
#include <Eigen/Core>
#include <vector>

#include "candide/geometry/pose.h"

namespace candide {

using CameraMatrix = Eigen::Matrix<double, 2, 4>;

// The affine camera M with image ≈ M·(P, 1) in least squares over the matches `indices`
// (at least 4; image 2×n, points 3×n). Solved in centred coordinates, where the 2×3 part is
// B = U Pᵀ (P Pᵀ)⁻¹. Returns false when the points are too close to a plane — their spread
// in the thinnest direction below `min_conditioning` times that in the widest — since the
// depth column of M is then decided by noise alone.
bool solve_affine_camera(const Eigen::Matrix2Xd& image, const Eigen::Matrix3Xd& points,
                         const std::vector<int>& indices, CameraMatrix& M, double min_conditioning = 0.05);

// Reprojection distance (pixels) of every match under the pose.
Eigen::VectorXd reprojection_distances(const Pose& pose, const Eigen::Matrix2Xd& image,
                                       const Eigen::Matrix3Xd& points);

// Gauss–Newton on b = [θx θy θz tx ty s], minimising Σ‖p_i − s·P2(R·P_i) − t‖² over
// `indices`. Each step is damped to at most 5° and 10 % of the scale, so a poor start
// cannot jump to a mirror solution.
Pose refine_pose(const Eigen::Matrix2Xd& image, const Eigen::Matrix3Xd& points, const std::vector<int>& indices,
                 Pose start, int iterations = 5);

struct RansacSettings {
  int iterations = 200;        // minimal samples drawn
  double threshold_px = 2.0;   // an inlier reprojects closer than this
  int hypotheses = 3;          // distinct refit hypotheses kept (the texture term chooses)
  double min_conditioning = 0.05;  // see solve_affine_camera
  int refine_iterations = 5;   // Gauss–Newton steps per refit round
  unsigned seed = 1;           // std::mt19937: the same matches give the same pose
};

struct PoseHypothesis {
  Pose pose;
  int inliers = 0;
  double cost = 0;  // MSAC score Σ min(d², T²): inliers count by their residual, not just 1
};

struct RansacPoseResult {
  bool ok = false;                         // some sample gave a hypothesis with ≥ 4 inliers
  std::vector<PoseHypothesis> hypotheses;  // best (lowest cost) first, each refit on its inliers
  std::vector<char> inlier;                // per match, for hypotheses[0]
  int samples = 0, degenerate = 0;         // minimal samples drawn, and rejected as near-planar
};

// Needs at least 4 matches; with fewer, or no non-degenerate sample, ok is false.
RansacPoseResult estimate_pose_ransac(const Eigen::Matrix2Xd& image, const Eigen::Matrix3Xd& points,
                                      const RansacSettings& settings = {});

}  // namespace candide
