// The Levenberg–Marquardt loop the fits share (fit/marquardt_step.h), on problems whose
// answers are known in closed form: it must reach them, keep a bound, stop where the cost is
// zero, and a parameter held at its bound must not move in the step.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <cmath>

#include "candide/fit/marquardt_step.h"

namespace candide {
namespace {

// f(q) = Σ_i w_i (q_i − t_i)² + (q_0 − q_1)², a coupled quadratic with the exact Jacobian.
struct Quadratic {
  Eigen::VectorXd t = Eigen::Vector3d(1.0, -2.0, 0.5);
  Eigen::VectorXd w = Eigen::Vector3d(1.0, 4.0, 9.0);
  Eigen::VectorXd lo = Eigen::VectorXd::Constant(3, -HUGE_VAL), hi = Eigen::VectorXd::Constant(3, HUGE_VAL);

  Eigen::VectorXd residuals(const Eigen::VectorXd& q) const {
    Eigen::VectorXd r(4);
    for (int i = 0; i < 3; ++i) r[i] = std::sqrt(w[i]) * (q[i] - t[i]);
    r[3] = q[0] - q[1];
    return r;
  }
  Eigen::MatrixXd jacobian() const {
    Eigen::MatrixXd J = Eigen::MatrixXd::Zero(4, 3);
    for (int i = 0; i < 3; ++i) J(i, i) = std::sqrt(w[i]);
    J(3, 0) = 1;
    J(3, 1) = -1;
    return J;
  }
  MarquardtProblem problem() const {
    MarquardtProblem p;
    p.linearise = [this](const Eigen::VectorXd& q) -> DampedStep {
      const NormalEquations ne = weighted_normal_equations(jacobian(), residuals(q), Eigen::VectorXd::Ones(4));
      const BoundedNormalEquations normal(ne.H, ne.g, q, lo, hi);
      return [normal](double lambda) { return normal.step(lambda); };
    };
    p.clamp = [this](Eigen::VectorXd& q) { q = q.cwiseMax(lo).cwiseMin(hi); };
    p.valid = [](const Eigen::VectorXd& q) { return q.allFinite(); };
    p.cost = [this](const Eigen::VectorXd& q) { return residuals(q).squaredNorm(); };
    p.converged = [](double previous, double now, double step) {
      return previous - now <= 1e-14 * now || step < 1e-12;
    };
    return p;
  }
};

TEST(MarquardtStep, ReachesTheLeastSquaresAnswer) {
  const Quadratic f;
  // r(q) = J q + r(0) is affine: the answer solves the normal equations JᵀJ q = −Jᵀ r(0).
  const Eigen::MatrixXd J = f.jacobian();
  const Eigen::VectorXd answer = (J.transpose() * J).ldlt().solve(-J.transpose() * f.residuals(Eigen::VectorXd::Zero(3)));
  const MarquardtResult r = minimise_marquardt(f.problem(), Eigen::Vector3d(10, 10, 10));
  EXPECT_GT(r.iterations, 0);
  EXPECT_LT(r.cost, r.initial_cost);
  // It stops once a step gains at most 10⁻¹⁴ of the cost: the cost is then the least one to
  // about that precision, and the parameters (curvatures 1–10 here) are close to the answer.
  const double best = f.residuals(answer).squaredNorm();
  EXPECT_LE(r.cost - best, 1e-12 * best);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(r.q[i], answer[i], 1e-6) << "parameter " << i;
}

TEST(MarquardtStep, KeepsABoundAndSolvesTheRestAroundIt) {
  Quadratic f;
  f.lo[1] = 0.0;  // q_1 wants to be about −2
  const MarquardtResult r = minimise_marquardt(f.problem(), Eigen::Vector3d(0, 0.5, 0));
  EXPECT_DOUBLE_EQ(r.q[1], 0.0);
  // With q_1 = 0 the rest is separable: q_0 minimises (q_0 − 1)² + q_0², q_2 = t_2.
  EXPECT_NEAR(r.q[0], 0.5, 1e-9);
  EXPECT_NEAR(r.q[2], 0.5, 1e-9);
}

TEST(MarquardtStep, AZeroCostIsAlreadyTheAnswer) {
  Quadratic f;
  f.t = Eigen::Vector3d(2, 2, 2);
  const MarquardtResult r = minimise_marquardt(f.problem(), Eigen::Vector3d(2, 2, 2));
  EXPECT_EQ(r.iterations, 0);
  EXPECT_EQ(r.cost, 0.0);
  EXPECT_EQ(r.q, Eigen::VectorXd(Eigen::Vector3d(2, 2, 2)));
}

TEST(MarquardtStep, AHeldParameterDoesNotMoveInTheStep) {
  Eigen::MatrixXd H(2, 2);
  H << 4, 1, 1, 3;
  const Eigen::VectorXd g = Eigen::Vector2d(1, -2);  // the cost falls as q_1 grows: −g points up
  const Eigen::VectorXd q = Eigen::Vector2d(0, 1);
  const Eigen::VectorXd lo = Eigen::Vector2d(-HUGE_VAL, 0), hi = Eigen::Vector2d(HUGE_VAL, 1);  // q_1 at its top
  const Eigen::VectorXd held = BoundedNormalEquations(H, g, q, lo, hi).step(0.0);
  EXPECT_EQ(held[1], 0.0);
  EXPECT_DOUBLE_EQ(held[0], -1.0 / 4.0);  // q_0 alone: H_00 δ = −g_0
  // Unbounded, both move, by the full Newton step.
  const Eigen::VectorXd free =
      BoundedNormalEquations(H, g, q, Eigen::VectorXd::Constant(2, -HUGE_VAL), Eigen::VectorXd::Constant(2, HUGE_VAL))
          .step(0.0);
  const Eigen::VectorXd newton = H.ldlt().solve(-g);
  EXPECT_NEAR(free[0], newton[0], 1e-12);
  EXPECT_NEAR(free[1], newton[1], 1e-12);
  EXPECT_GT(free[1], 0.0);
}

}  // namespace
}  // namespace candide
