#include "candide/fit/key_refit.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "candide/fit/marquardt_step.h"
#include "candide/fit/point_normal_equations.h"
#include "candide/geometry/fit.h"
#include "candide/geometry/projection.h"
#include "candide/util/input_error.h"

namespace candide {
namespace {

constexpr int kIterationsPerRound = 30;
constexpr double kInf = std::numeric_limits<double>::infinity();

Eigen::VectorXd vertex_moves(const ShapeBasis& basis, const Eigen::VectorXd& b, const Eigen::Matrix2Xd& approved) {
  return (project_parameters(b, basis) - approved).colwise().norm().transpose();
}

// min over b of Σ_i w_i ‖p_i(b) − approved_i‖² from `start`, within [lo, hi].
Eigen::VectorXd weighted_fit(const ShapeBasis& basis, const Eigen::Matrix2Xd& approved, const Eigen::VectorXd& w,
                             const Eigen::VectorXd& start, const Eigen::VectorXd& lo, const Eigen::VectorXd& hi) {
  const int k = basis.free_count();
  const Eigen::VectorXd sqrt_w2 = point_row_weights(w);
  MarquardtProblem problem;
  problem.max_iterations = kIterationsPerRound;
  problem.linearise = [&](const Eigen::VectorXd& q) -> DampedStep {
    const NormalEquations ne =
        point_normal_equations(pose_of(q), basis.shape(q.tail(k)), basis.animation_basis(), approved, sqrt_w2);
    const BoundedNormalEquations normal(ne.H, ne.g, q, lo, hi);
    return [normal](double lambda) { return normal.step(lambda); };
  };
  problem.clamp = [&](Eigen::VectorXd& q) { q = q.cwiseMax(lo).cwiseMin(hi); };
  problem.cost = [&](const Eigen::VectorXd& q) {
    return (w.array() * (project_parameters(q, basis) - approved).colwise().squaredNorm().transpose().array()).sum();
  };
  problem.converged = [](double previous, double now, double step) {
    return previous - now <= 1e-14 * previous || step < 1e-11;
  };
  return minimise_marquardt(problem, start).q;
}

}  // namespace

KeyRefitResult refit_key_to_vertices(const ShapeBasis& basis, const Eigen::Matrix2Xd& approved,
                                     const Eigen::VectorXd& start_b, const KeyRefitSettings& settings) {
  const int n = basis.vertex_count(), k = basis.free_count(), nb = kPoseParams + k;
  if (approved.cols() != n || !approved.allFinite())
    throw InputError("A key frame's approved vertices must be " + std::to_string(n) + " finite points.");
  if (start_b.size() != nb || !start_b.allFinite() || !(start_b[5] > 0))
    throw InputError("A key frame's fit is not a valid pose with " + std::to_string(k) + " animation units.");

  // The pose is free; the AUs keep their ranges (never narrower than where the frame was).
  Eigen::VectorXd lo = Eigen::VectorXd::Constant(nb, -kInf), hi = Eigen::VectorXd::Constant(nb, kInf);
  if (settings.keep_unit_ranges)
    for (int j = 0; j < k; ++j) {
      lo[kPoseParams + j] = std::min(basis.range(j).lo, start_b[kPoseParams + j]);
      hi[kPoseParams + j] = std::max(basis.range(j).hi, start_b[kPoseParams + j]);
    }

  KeyRefitResult result;
  Eigen::VectorXd w = Eigen::VectorXd::Constant(n, 1.0 / n);  // round 1: the plain least squares
  Eigen::VectorXd q = start_b.cwiseMax(lo).cwiseMin(hi);
  // The frame's own fit is the first candidate, so a re-fit never leaves it worse (or without
  // a fit, should every round fail).
  result.b = q;
  result.largest_move = vertex_moves(basis, q, approved).maxCoeff();
  for (int round = 0; round < std::max(1, settings.max_rounds); ++round) {
    q = weighted_fit(basis, approved, w, q, lo, hi);
    const Eigen::VectorXd moves = vertex_moves(basis, q, approved);
    const double largest = moves.maxCoeff();
    if (!std::isfinite(largest)) break;
    // Σw = 1, so this is a weighted mean of the squared moves at this weighting's optimum:
    // every b has its largest move at or above it.
    result.floor = std::max(result.floor, std::sqrt((w.array() * moves.array().square()).sum()));
    if (round == 0) result.least_squares_move = largest;
    if (largest < result.largest_move) {
      result.largest_move = largest;
      result.b = q;
    }
    result.rounds = round + 1;
    if (largest <= 0 || result.largest_move - result.floor <= settings.relative_gap * result.largest_move) break;
    // Lawson's update: each weight grows with its vertex's move.
    w = w.cwiseProduct(moves);
    w /= w.sum();
  }
  return result;
}

}  // namespace candide
