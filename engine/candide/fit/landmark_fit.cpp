#include "candide/fit/landmark_fit.h"

#include <Eigen/QR>
#include <algorithm>
#include <cmath>

#include "candide/geometry/projection.h"
#include "candide/fit/marquardt_step.h"
#include "candide/fit/point_normal_equations.h"
#include "candide/util/input_error.h"

namespace candide {
namespace {

constexpr int kMaxIterations = 200;

struct Problem {
  const ShapeBasis& basis;
  const Eigen::MatrixXd* blend;  // m×n: landmark k is Σ_i blend(k, i)·p_i; null: landmark i is vertex i
  Eigen::Matrix2Xd target;  // a copy: points of weight 0 may be NaN and are zeroed here
  Eigen::VectorXd w;  // per landmark
  double weight_sum = 0;
  // The parameters are q = [b | σ]; σ only when the shape units are solved.
  const ShapeUnitSolve* shape = nullptr;  // null: σ stays the basis'
  LandmarkPrior prior = {};               // all 0: no prior on pitch, yaw and the AUs
  Eigen::VectorXd sigma0 = {};            // the σ folded into basis.base()
  int k = 0, m = 0;                       // free AUs, shape units solved (0 without `shape`)

  // The landmarks of projected vertices p (2×n).
  Eigen::Matrix2Xd landmarks(const Eigen::Matrix2Xd& p) const {
    if (!blend) return p;
    return p * blend->transpose();
  }

  // Eq. 1 for q: ḡ + Sσ₀ + Aα (the basis' own shape), plus S(σ − σ₀) when σ is solved.
  void shape_into(const Eigen::VectorXd& q, Eigen::VectorXd& g) const {
    basis.shape_into(q.segment(kPoseParams, k), g);
    if (m) g.noalias() += basis.shape_basis() * (q.tail(m) - sigma0);
  }

  double lo(int j) const { return j < kPoseParams + k ? basis.range(j - kPoseParams).lo : shape->lo; }
  double hi(int j) const { return j < kPoseParams + k ? basis.range(j - kPoseParams).hi : shape->hi; }
  void clamp_units(Eigen::VectorXd& q) const {
    for (int j = kPoseParams; j < q.size(); ++j) q[j] = std::clamp(q[j], lo(j), hi(j));
  }

  // Σ_k w_k ‖l_k(q) − target_k‖², plus μ‖σ − σ₀‖² when σ is solved, plus the rotation prior.
  double cost(const Eigen::VectorXd& q) const {
    Eigen::VectorXd g;
    shape_into(q, g);
    const Eigen::Matrix2Xd l = landmarks(project(pose_of(q), g));
    double c = ((l - target).colwise().squaredNorm().transpose().array() * w.array()).sum();
    c += prior.pitch_pull * std::pow(q[0] - prior.pitch_centre, 2) + prior.yaw_pull * std::pow(q[1] - prior.yaw_centre, 2);
    c += prior.unit_pull * q.segment(kPoseParams, k).squaredNorm();
    return m ? c + shape->pull * (q.tail(m) - sigma0).squaredNorm() : c;
  }
};

// Eq. 2 read backwards: the 2×4 affine camera M minimising Σ w_i ‖M (P_i, 1) − p_i‖², one
// 4-unknown linear least-squares problem per image row.
Eigen::VectorXd linear_start(const Problem& pr) {
  const ShapeBasis& basis = pr.basis;
  Eigen::Matrix3Xd P = Eigen::Map<const Eigen::Matrix3Xd>(basis.base().data(), 3, basis.vertex_count());
  if (pr.blend) P = P * pr.blend->transpose();
  const int n = static_cast<int>(P.cols());
  Eigen::MatrixXd A(n, 4);
  Eigen::MatrixXd rhs(n, 2);
  for (int i = 0; i < n; ++i) {
    const double sw = std::sqrt(pr.w[i]);
    A.row(i) << sw * P(0, i), sw * P(1, i), sw * P(2, i), sw;
    rhs.row(i) = sw * pr.target.col(i).transpose();
  }
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(A);
  qr.setThreshold(1e-9);
  if (qr.rank() < 4)
    throw InputError("A fit to landmarks needs at least four weighted points that do not lie in one plane.");
  const Eigen::MatrixXd m = qr.solve(rhs);  // 4×2
  Eigen::Matrix<double, 2, 4> M = m.transpose();
  Eigen::VectorXd b = Eigen::VectorXd::Zero(kPoseParams + basis.free_count());
  set_pose(b, pose_from_camera_matrix(M));
  return b;
}

// The problem's weights and targets, checked: one sentence per kind of bad input.
Problem make_problem(const ShapeBasis& basis, const Eigen::MatrixXd* blend, const Eigen::Matrix2Xd& target,
                     const std::vector<double>* weights, const std::optional<ShapeUnitSolve>& shape,
                     const std::optional<LandmarkPrior>& prior) {
  const int n = static_cast<int>(target.cols());  // landmarks
  Problem pr{basis, blend, target, Eigen::VectorXd::Ones(n)};
  pr.k = basis.free_count();
  if (prior) {
    for (double pull : {prior->pitch_pull, prior->yaw_pull, prior->unit_pull})
      if (!std::isfinite(pull) || pull < 0) throw InputError("A prior weight of a landmark fit is not a finite number ≥ 0.");
    pr.prior = *prior;
  }
  if (shape) {
    if (!(shape->lo <= shape->hi) || !std::isfinite(shape->pull) || shape->pull < 0)
      throw InputError("The shape-unit range of a landmark fit is empty or its pull is not a finite number ≥ 0.");
    pr.shape = &*shape;
    pr.sigma0 = basis.shape_parameters();
    pr.m = static_cast<int>(pr.sigma0.size());
  }
  if (weights) {
    if (static_cast<int>(weights->size()) != n)
      throw InputError("The landmark weights have " + std::to_string(weights->size()) + " values, but there are " +
                       std::to_string(n) + " landmarks.");
    for (int i = 0; i < n; ++i) {
      const double wi = (*weights)[i];
      if (!std::isfinite(wi) || wi < 0) throw InputError("Landmark weight " + std::to_string(i) + " is not a finite number ≥ 0.");
      pr.w[i] = wi;
    }
  }
  for (int i = 0; i < n; ++i) {
    if (pr.w[i] == 0)
      pr.target.col(i).setZero();  // NaN · 0 would still be NaN in the sums
    else if (!target.col(i).allFinite())
      throw InputError("Landmark " + std::to_string(i) + " is not a finite point.");
  }
  pr.weight_sum = pr.w.sum();
  if (!(pr.weight_sum > 0)) throw InputError("A fit to landmarks needs at least one vertex with weight.");
  return pr;
}

// Where the iterations start: the given fit, else the linear start; σ at the basis' own.
Eigen::VectorXd starting_point(const Problem& pr, const std::optional<Eigen::VectorXd>& start) {
  const int nb = kPoseParams + pr.k;
  Eigen::VectorXd b(nb + pr.m);
  if (start) {
    if (start->size() != nb)
      throw InputError("The start of a landmark fit has " + std::to_string(start->size()) + " parameters, expected " +
                       std::to_string(nb) + ".");
    b.head(nb) = *start;
    if (!start->allFinite() || b[5] <= 0) throw InputError("The start of a landmark fit is not a valid pose.");
  } else {
    b.head(nb) = linear_start(pr);
  }
  if (pr.m) b.tail(pr.m) = pr.sigma0;
  pr.clamp_units(b);
  return b;
}

// Levenberg–Marquardt from b: the Gauss–Newton normal equations of the weighted landmark
// misses (plus the σ pull), each unit kept inside its range.
MarquardtResult minimise(const Problem& pr, const Eigen::VectorXd& b) {
  const ShapeBasis& basis = pr.basis;
  const int np = static_cast<int>(b.size());
  // The deformation columns of the Jacobian: the free AUs, then the shape units when solved.
  Eigen::MatrixXd deformation;
  if (pr.m) {
    deformation.resize(basis.animation_basis().rows(), pr.k + pr.m);
    deformation << basis.animation_basis(), basis.shape_basis();
  }
  const Eigen::MatrixXd& columns = pr.m ? deformation : basis.animation_basis();

  // Bounds per parameter: the pose is free, the units keep their ranges.
  Eigen::VectorXd lo = Eigen::VectorXd::Constant(np, -HUGE_VAL), hi = Eigen::VectorXd::Constant(np, HUGE_VAL);
  for (int j = kPoseParams; j < np; ++j) {
    lo[j] = pr.lo(j);
    hi[j] = pr.hi(j);
  }
  const Eigen::VectorXd sqrt_w2 = point_row_weights(pr.w);
  MarquardtProblem problem;
  problem.max_iterations = kMaxIterations;
  problem.linearise = [&](const Eigen::VectorXd& q) -> DampedStep {
    Eigen::VectorXd g;
    pr.shape_into(q, g);
    NormalEquations ne = point_normal_equations(pose_of(q), g, columns, pr.target, sqrt_w2, pr.blend);
    if (pr.m) {  // the pull μ‖σ − σ₀‖²: μ on H's σ diagonal, μ(σ − σ₀) in the gradient
      ne.H.bottomRightCorner(pr.m, pr.m).diagonal().array() += pr.shape->pull;
      ne.g.tail(pr.m) += pr.shape->pull * (q.tail(pr.m) - pr.sigma0);
    }
    // The prior μ (θ − c)² and μα‖α‖²: μ on H's diagonal, μ times the miss in the gradient.
    ne.H(0, 0) += pr.prior.pitch_pull;
    ne.H(1, 1) += pr.prior.yaw_pull;
    ne.g[0] += pr.prior.pitch_pull * (q[0] - pr.prior.pitch_centre);
    ne.g[1] += pr.prior.yaw_pull * (q[1] - pr.prior.yaw_centre);
    ne.H.diagonal().segment(kPoseParams, pr.k).array() += pr.prior.unit_pull;
    ne.g.segment(kPoseParams, pr.k) += pr.prior.unit_pull * q.segment(kPoseParams, pr.k);
    // A unit held at a bound that the gradient pushes further out stays put this step.
    const BoundedNormalEquations normal(ne.H, ne.g, q, lo, hi);
    return [normal](double lambda) { return normal.step(lambda); };
  };
  problem.clamp = [&](Eigen::VectorXd& q) { pr.clamp_units(q); };
  problem.cost = [&](const Eigen::VectorXd& q) { return pr.cost(q); };
  // Converged when the step no longer changes the answer at double precision.
  problem.converged = [](double previous, double now, double step) {
    return previous - now <= 1e-14 * now || step < 1e-12;
  };
  return minimise_marquardt(problem, b);
}

// Levenberg–Marquardt over q = [b | σ] (σ only with `shape`) for landmarks that are
// vertices (blend null) or blends of them: the checked problem, its start, the iterations.
LandmarkFitResult solve(const ShapeBasis& basis, const Eigen::MatrixXd* blend, const Eigen::Matrix2Xd& target,
                        const std::vector<double>* weights, std::optional<Eigen::VectorXd> start,
                        const std::optional<ShapeUnitSolve>& shape, const std::optional<LandmarkPrior>& prior) {
  const Problem pr = make_problem(basis, blend, target, weights, shape, prior);
  const MarquardtResult run = minimise(pr, starting_point(pr, start));
  Eigen::VectorXd b = run.q;
  const int nb = kPoseParams + pr.k;

  LandmarkFitResult result;
  result.initial_rms = std::sqrt(run.initial_cost / pr.weight_sum);
  result.iterations = run.iterations;
  for (int k = 0; k < 3; ++k) b[k] = wrap_degrees(b[k]);
  result.b = b.head(nb);
  if (pr.m) result.sigma = b.tail(pr.m);
  result.rms = std::sqrt(run.cost / pr.weight_sum);
  return result;
}

}  // namespace

LandmarkFitResult fit_landmarks(const ShapeBasis& basis, const Eigen::Matrix2Xd& target,
                                const std::vector<double>* weights, std::optional<Eigen::VectorXd> start,
                                std::optional<ShapeUnitSolve> shape, std::optional<LandmarkPrior> prior) {
  if (target.cols() != basis.vertex_count())
    throw InputError("The landmarks have " + std::to_string(target.cols()) + " points, but the Candide model has " +
                     std::to_string(basis.vertex_count()) + " vertices.");
  return solve(basis, nullptr, target, weights, std::move(start), shape, prior);
}

LandmarkFitResult fit_blended_landmarks(const ShapeBasis& basis, const Eigen::MatrixXd& blend,
                                        const Eigen::Matrix2Xd& target, const std::vector<double>* weights,
                                        std::optional<Eigen::VectorXd> start, std::optional<ShapeUnitSolve> shape,
                                        std::optional<LandmarkPrior> prior) {
  if (blend.cols() != basis.vertex_count())
    throw InputError("The landmark blend has " + std::to_string(blend.cols()) + " columns, but the Candide model has " +
                     std::to_string(basis.vertex_count()) + " vertices.");
  if (target.cols() != blend.rows())
    throw InputError("There are " + std::to_string(target.cols()) + " landmarks for a blend of " +
                     std::to_string(blend.rows()) + " points.");
  return solve(basis, &blend, target, weights, std::move(start), shape, prior);
}

Eigen::VectorXd fit_parameters_to_landmarks(const ShapeBasis& basis, const Eigen::Matrix2Xd& target,
                                            const std::vector<double>* weights, std::optional<Eigen::VectorXd> start) {
  return fit_landmarks(basis, target, weights, std::move(start)).b;
}

}  // namespace candide
