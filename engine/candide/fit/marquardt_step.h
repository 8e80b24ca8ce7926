#pragma once
// The Levenberg–Marquardt loop the least-squares fits of fit/ share (landmarks, a dragged
// vertex, σ from many frames; engine/README.md, "Fitting to points"). Each solver says how
// to linearise its cost at q and how to solve the damped normal equations there; this loop
// owns the damping: λ starts at 10⁻³, a step that lowers the cost is taken and λ divided by
// 3 (not below 10⁻¹²), one that does not multiplies λ by 4, up to 30 tries an iteration,
// after which q is taken as a (constrained) minimum.
#include <Eigen/Core>
#include <functional>
#include <vector>

namespace candide {

// The step δ of the damped normal equations (H + λ D) δ = −g for damping λ, at the q the
// linearisation was made at.
using DampedStep = std::function<Eigen::VectorXd(double lambda)>;

// The validity test of a single b = [θx θy θz tx ty s …]: every value finite and s > 0.
bool finite_pose_and_units(const Eigen::VectorXd& q);

// The Gauss–Newton normal equations H = JᵀJ, g = Jᵀr of residuals r with Jacobian J, both
// weighted row by row by `row_weights` (√w of each residual) before they are multiplied.
struct NormalEquations {
  Eigen::MatrixXd H;
  Eigen::VectorXd g;
};
NormalEquations weighted_normal_equations(const Eigen::MatrixXd& J, const Eigen::VectorXd& r,
                                          const Eigen::VectorXd& row_weights);

struct MarquardtProblem {
  // Linearises the cost at q (its Gauss–Newton normal equations) and returns the step.
  std::function<DampedStep(const Eigen::VectorXd& q)> linearise;
  // Brings a candidate back inside the bounds (each solver has its own).
  std::function<void(Eigen::VectorXd& q)> clamp;
  // False for a candidate the cost must not see (not finite, a scale ≤ 0): it counts as worse.
  // The default suits one frame's b; a fit over several frames checks each frame's scale.
  std::function<bool(const Eigen::VectorXd& q)> valid = finite_pose_and_units;
  std::function<double(const Eigen::VectorXd& q)> cost;
  // Whether a step just taken ends the fit: it lowered the cost from `previous` to `now` and
  // moved no parameter by more than `step`.
  std::function<bool(double previous, double now, double step)> converged;
  int max_iterations = 200;
};

struct MarquardtResult {
  Eigen::VectorXd q;
  double initial_cost = 0;
  double cost = 0;
  int iterations = 0;  // linearisations made
};

// Minimises problem.cost from q (already inside the bounds). Stops at max_iterations, at a
// zero cost, when `converged` says so, or when no damping lowers the cost.
MarquardtResult minimise_marquardt(const MarquardtProblem& problem, Eigen::VectorXd q);

// The damped step of one linearisation when each parameter j may be held at a bound
// [lo_j, hi_j] (±∞: unbounded): a parameter at its bound that the gradient pushes further out
// stays put, and the others solve (H_f + λ D_f) δ_f = −g_f with Marquardt's scaling
// D = diag(H_f), floored so that a parameter the data leave unconstrained does not divide by 0.
class BoundedNormalEquations {
 public:
  BoundedNormalEquations(const Eigen::MatrixXd& H, const Eigen::VectorXd& gradient, const Eigen::VectorXd& q,
                         const Eigen::VectorXd& lo, const Eigen::VectorXd& hi);
  // δ over every parameter (0 for the held ones).
  Eigen::VectorXd step(double lambda) const;

 private:
  std::vector<int> free_;
  Eigen::MatrixXd H_;  // the free parameters' block
  Eigen::VectorXd g_, D_;
  Eigen::Index size_ = 0;
};

}  // namespace candide
