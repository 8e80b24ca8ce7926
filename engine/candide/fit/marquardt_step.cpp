#include "candide/fit/marquardt_step.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>

namespace candide {

bool finite_pose_and_units(const Eigen::VectorXd& q) { return q[5] > 0 && q.allFinite(); }

NormalEquations weighted_normal_equations(const Eigen::MatrixXd& J, const Eigen::VectorXd& r,
                                          const Eigen::VectorXd& row_weights) {
  const Eigen::MatrixXd Jw = row_weights.asDiagonal() * J;
  const Eigen::VectorXd rw = row_weights.cwiseProduct(r);
  return {Jw.transpose() * Jw, Jw.transpose() * rw};
}

MarquardtResult minimise_marquardt(const MarquardtProblem& problem, Eigen::VectorXd q) {
  MarquardtResult result;
  double cost = problem.cost(q);
  result.initial_cost = cost;
  double lambda = 1e-3;
  bool converged = false;
  // A zero cost cannot be lowered: nothing to do.
  for (int it = 0; it < problem.max_iterations && cost > 0 && !converged; ++it) {
    result.iterations = it + 1;
    const DampedStep step = problem.linearise(q);
    bool improved = false;
    for (int tries = 0; tries < 30 && !improved; ++tries) {
      Eigen::VectorXd candidate = q + step(lambda);
      problem.clamp(candidate);
      const double c = problem.valid(candidate) ? problem.cost(candidate) : HUGE_VAL;
      if (c < cost) {
        const double moved = (candidate - q).cwiseAbs().maxCoeff();
        converged = problem.converged(cost, c, moved);
        q = candidate;
        cost = c;
        lambda = std::max(lambda / 3, 1e-12);
        improved = true;
      } else {
        lambda *= 4;
      }
    }
    if (!improved) break;  // no step lowers the cost: at a (constrained) minimum
  }
  result.q = std::move(q);
  result.cost = cost;
  return result;
}

BoundedNormalEquations::BoundedNormalEquations(const Eigen::MatrixXd& H, const Eigen::VectorXd& gradient,
                                               const Eigen::VectorXd& q, const Eigen::VectorXd& lo,
                                               const Eigen::VectorXd& hi)
    : size_(q.size()) {
  for (Eigen::Index j = 0; j < size_; ++j) {
    const bool held = (q[j] <= lo[j] && gradient[j] > 0) || (q[j] >= hi[j] && gradient[j] < 0);
    if (!held) free_.push_back(static_cast<int>(j));
  }
  const int nf = static_cast<int>(free_.size());
  H_.resize(nf, nf);
  g_.resize(nf);
  for (int a = 0; a < nf; ++a) {
    g_[a] = gradient[free_[a]];
    for (int c = 0; c < nf; ++c) H_(a, c) = H(free_[a], free_[c]);
  }
  D_ = H_.diagonal().cwiseMax(1e-12 * std::max(1.0, H_.diagonal().maxCoeff()));
}

Eigen::VectorXd BoundedNormalEquations::step(double lambda) const {
  Eigen::MatrixXd Ha = H_;
  Ha.diagonal() += lambda * D_;
  const Eigen::VectorXd delta = Ha.ldlt().solve(-g_);
  Eigen::VectorXd full = Eigen::VectorXd::Zero(size_);
  for (size_t a = 0; a < free_.size(); ++a) full[free_[a]] = delta[static_cast<Eigen::Index>(a)];
  return full;
}

}  // namespace candide
