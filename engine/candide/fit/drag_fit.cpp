#include "candide/fit/drag_fit.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "candide/geometry/fit.h"
#include "candide/geometry/projection.h"
#include "candide/fit/marquardt_step.h"
#include "candide/fit/point_normal_equations.h"
#include "candide/util/input_error.h"

namespace candide {
namespace {

constexpr int kMaxIterations = 100;
constexpr double kInf = std::numeric_limits<double>::infinity();

struct DragProblem {
  const ShapeBasis& basis;
  int k = 0, m = 0;            // free AUs; shape units solved (0 unless solve_shape)
  Eigen::VectorXd q0;          // drag-start [b | σ]
  Eigen::Matrix2Xd start;      // the drag-start vertices p⁰
  Eigen::Matrix2Xd target;     // the cursor for the dragged vertex, drag-start points for the rest
  Eigen::VectorXd w;           // per vertex
  Eigen::VectorXd mu;          // per parameter
  Eigen::VectorXd lo, hi;      // per parameter
  Eigen::MatrixXd columns;     // the Jacobian's deformation columns: [A] or [A | S]
  std::vector<int> held;       // the far vertices held within hold_px (empty: no hold)
  double hold_px = 0, hold_weight = 0;

  // The part of each held vertex's move beyond hold_px (0 inside it).
  double excess(const Eigen::Matrix2Xd& p, int i) const { return std::max(0.0, (p.col(i) - start.col(i)).norm() - hold_px); }

  void shape_into(const Eigen::VectorXd& q, Eigen::VectorXd& g) const {
    basis.shape_into(q.segment(kPoseParams, k), g);
    if (m) g.noalias() += basis.shape_basis() * (q.tail(m) - q0.tail(m));
  }
  Eigen::Matrix2Xd points(const Eigen::VectorXd& q) const {
    Eigen::VectorXd g;
    shape_into(q, g);
    return project(pose_of(q), g);
  }
  double cost(const Eigen::VectorXd& q) const {
    const Eigen::Matrix2Xd p = points(q);
    double c = ((p - target).colwise().squaredNorm().transpose().array() * w.array()).sum();
    for (int i : held) c += hold_weight * std::pow(excess(p, i), 2);
    return c + (mu.array() * (q - q0).array().square()).sum();
  }
  void clamp(Eigen::VectorXd& q) const { q = q.cwiseMax(lo).cwiseMin(hi); }
};

DragProblem make_problem(const ShapeBasis& basis, const Eigen::VectorXd& start_b, int dragged,
                         const Eigen::Vector2d& cursor, const std::vector<int>& pinned, bool solve_shape,
                         const DragFitSettings& s) {
  const int n = basis.vertex_count();
  DragProblem pr{basis, 0, 0, {}, {}, {}, {}, {}, {}, {}, {}, {}, 0, 0};
  pr.k = basis.free_count();
  pr.m = solve_shape ? static_cast<int>(basis.shape_parameters().size()) : 0;
  const int nb = kPoseParams + pr.k, np = nb + pr.m;
  if (start_b.size() != nb || !start_b.allFinite() || !(start_b[5] > 0))
    throw InputError("The start of a vertex drag is not a valid pose with " + std::to_string(pr.k) + " animation units.");
  if (dragged < 0 || dragged >= n) throw InputError("The dragged vertex " + std::to_string(dragged) + " is not a model vertex.");
  if (!cursor.allFinite()) throw InputError("The cursor of a vertex drag is not a finite point.");
  pr.q0.resize(np);
  pr.q0.head(nb) = start_b;
  if (pr.m) pr.q0.tail(pr.m) = basis.shape_parameters();

  // Weights: the dragged vertex, the pinned ones, and the rest held harder the farther away.
  const Eigen::Matrix2Xd p0 = pr.points(pr.q0);
  const double face_width = std::max(1.0, p0.row(0).maxCoeff() - p0.row(0).minCoeff());
  pr.start = p0;
  pr.target = p0;
  pr.w.resize(n);
  for (int i = 0; i < n; ++i) {
    const double d = (p0.col(i) - p0.col(dragged)).norm() / face_width;
    pr.w[i] = s.other_near + s.other_far * d * d;
  }
  for (int v : pinned)
    if (v >= 0 && v < n) pr.w[v] = s.pinned_weight;
  pr.w[dragged] = s.dragged_weight;
  pr.target.col(dragged) = cursor;

  // Pulls toward the drag-start parameters.
  pr.mu.resize(np);
  const double scale_per_percent = 100.0 / start_b[5];
  pr.mu << s.pull_angle, s.pull_angle, s.pull_angle, s.pull_translation, s.pull_translation,
      s.pull_scale_percent * scale_per_percent * scale_per_percent, Eigen::VectorXd::Constant(pr.k, s.pull_au),
      Eigen::VectorXd::Constant(pr.m, s.pull_su);

  // Bounds: tilt and roll in a plausible range (never narrower than where the drag began),
  // units in their ranges, translation and scale free (scale stays > 0 in the step check).
  pr.lo = Eigen::VectorXd::Constant(np, -kInf);
  pr.hi = Eigen::VectorXd::Constant(np, kInf);
  for (int a = 0; a < 3; ++a) {
    const double limit = a < 2 ? s.max_tilt : s.max_roll;
    pr.lo[a] = std::min(-limit, start_b[a]);
    pr.hi[a] = std::max(limit, start_b[a]);
  }
  for (int j = 0; j < pr.k; ++j) {
    pr.lo[kPoseParams + j] = std::min(basis.range(j).lo, start_b[kPoseParams + j]);
    pr.hi[kPoseParams + j] = std::max(basis.range(j).hi, start_b[kPoseParams + j]);
  }
  for (int j = 0; j < pr.m; ++j) {
    pr.lo[nb + j] = std::min(s.su_lo, pr.q0[nb + j]);
    pr.hi[nb + j] = std::max(s.su_hi, pr.q0[nb + j]);
  }
  if (pr.m) {
    pr.columns.resize(basis.animation_basis().rows(), pr.k + pr.m);
    pr.columns << basis.animation_basis(), basis.shape_basis();
  } else {
    pr.columns = basis.animation_basis();
  }
  // A dragged vertex no solved unit moves: hold the far face (see the header).
  if (pr.columns.middleRows(3 * dragged, 3).cwiseAbs().maxCoeff() == 0) {
    pr.hold_px = s.hold_px;
    pr.hold_weight = s.hold_weight;
    for (int i = 0; i < n; ++i)
      if ((p0.col(i) - p0.col(dragged)).norm() > s.hold_reach * face_width) pr.held.push_back(i);
  }
  return pr;
}

}  // namespace

DragFitResult fit_vertex_drag(const ShapeBasis& basis, const Eigen::VectorXd& start_b, int dragged,
                              const Eigen::Vector2d& cursor, const std::vector<int>& pinned, bool solve_shape,
                              const DragFitSettings& settings) {
  const DragProblem pr = make_problem(basis, start_b, dragged, cursor, pinned, solve_shape, settings);
  const int np = static_cast<int>(pr.q0.size());
  const Eigen::VectorXd sqrt_w2 = point_row_weights(pr.w);

  MarquardtProblem problem;
  problem.max_iterations = kMaxIterations;
  problem.linearise = [&](const Eigen::VectorXd& q) -> DampedStep {
    Eigen::VectorXd g;
    pr.shape_into(q, g);
    const Pose pose = pose_of(q);
    const Eigen::Matrix2Xd p = project(pose, g);
    const Eigen::Matrix2Xd misses = p - pr.target;
    const Eigen::MatrixXd J = projection_jacobian(pose, g, pr.columns);
    NormalEquations ne = weighted_normal_equations(J, misses.reshaped(), sqrt_w2);
    // The hold: a held vertex beyond hold_px adds the residual ‖p_i − p_i⁰‖ − hold_px, whose
    // Jacobian is the unit direction of its move times its two rows of J.
    for (int i : pr.held) {
      const double e = pr.excess(p, i);
      if (e <= 0) continue;
      const Eigen::Vector2d u = (p.col(i) - pr.start.col(i)).normalized();
      const Eigen::RowVectorXd row = u.x() * J.row(2 * i) + u.y() * J.row(2 * i + 1);
      ne.H.noalias() += pr.hold_weight * row.transpose() * row;
      ne.g.noalias() += pr.hold_weight * e * row.transpose();
    }
    // The pulls μ(q − q₀)² toward the drag-start parameters.
    ne.H.diagonal() += pr.mu;
    ne.g += pr.mu.cwiseProduct(q - pr.q0);
    // A parameter on a bound that the gradient pushes further out stays there this step.
    const BoundedNormalEquations normal(ne.H, ne.g, q, pr.lo, pr.hi);
    return [normal](double lambda) { return normal.step(lambda); };
  };
  problem.clamp = [&](Eigen::VectorXd& q) { pr.clamp(q); };
  problem.cost = [&](const Eigen::VectorXd& q) { return pr.cost(q); };
  // Looser than a landmark fit's: the drag is solved again at every pointer move, so it stops
  // once a step gains less than 10⁻¹² of the cost.
  problem.converged = [](double previous, double now, double step) {
    return previous - now <= 1e-12 * previous || step < 1e-10;
  };
  const MarquardtResult run = minimise_marquardt(problem, pr.q0);
  const Eigen::VectorXd& q = run.q;
  DragFitResult result;
  result.iterations = run.iterations;
  const int nb = kPoseParams + pr.k;
  result.b = q.head(nb);
  if (pr.m) result.sigma = q.tail(pr.m);
  for (int j = 0; j < np; ++j) {
    if (j >= 3 && j < kPoseParams) continue;  // translation and scale have no bound
    const double tol = 1e-6 * std::max(1.0, std::abs(pr.hi[j] - pr.lo[j]));
    if (q[j] <= pr.lo[j] + tol || q[j] >= pr.hi[j] - tol) result.at_bound.push_back(j);
  }
  result.dragged_miss = (pr.points(q).col(dragged) - cursor).norm();
  result.held_by_face = !pr.held.empty();
  return result;
}

}  // namespace candide
