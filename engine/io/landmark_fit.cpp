#include "io/landmark_fit.h"

#include <Eigen/Cholesky>
#include <Eigen/QR>
#include <algorithm>
#include <cmath>

#include "geometry/projection.h"
#include "io/pts_file.h"
#include "util/input_error.h"

namespace candide {
namespace {

constexpr int kMaxIterations = 200;

struct Problem {
  const ShapeBasis& basis;
  Eigen::Matrix2Xd target;  // a copy: points of weight 0 may be NaN and are zeroed here
  Eigen::VectorXd w;  // per vertex
  double weight_sum = 0;

  // Σ w_i ‖p_i(b) − target_i‖².
  double cost(const Eigen::VectorXd& b) const {
    const Eigen::Matrix2Xd p = project_parameters(b, basis);
    return ((p - target).colwise().squaredNorm().transpose().array() * w.array()).sum();
  }
};

// Eq. 2 read backwards: the 2×4 affine camera M minimising Σ w_i ‖M (P_i, 1) − p_i‖², one
// 4-unknown linear least-squares problem per image row.
Eigen::VectorXd linear_start(const Problem& pr) {
  const ShapeBasis& basis = pr.basis;
  const int n = basis.vertex_count();
  Eigen::Map<const Eigen::Matrix3Xd> P(basis.base().data(), 3, n);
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
    throw InputError("A fit to landmarks needs at least four weighted vertices that do not lie in one plane.");
  const Eigen::MatrixXd m = qr.solve(rhs);  // 4×2
  Eigen::Matrix<double, 2, 4> M = m.transpose();
  Eigen::VectorXd b = Eigen::VectorXd::Zero(kPoseParams + basis.free_count());
  set_pose(b, pose_from_camera_matrix(M));
  return b;
}

void clamp_units(const ShapeBasis& basis, Eigen::VectorXd& b) {
  for (int j = 0; j < basis.free_count(); ++j)
    b[kPoseParams + j] = std::clamp(b[kPoseParams + j], basis.range(j).lo, basis.range(j).hi);
}

double wrap_degrees(double a) {
  a = std::fmod(a + 180.0, 360.0);
  if (a < 0) a += 360.0;
  return a - 180.0;
}

}  // namespace

LandmarkFitResult fit_landmarks(const ShapeBasis& basis, const Eigen::Matrix2Xd& target,
                                const std::vector<double>* weights, std::optional<Eigen::VectorXd> start) {
  const int n = basis.vertex_count();
  const int np = kPoseParams + basis.free_count();
  if (target.cols() != n)
    throw InputError("The landmarks have " + std::to_string(target.cols()) + " points, but the Candide model has " +
                     std::to_string(n) + " vertices.");
  Problem pr{basis, target, Eigen::VectorXd::Ones(n)};
  if (weights) {
    if (static_cast<int>(weights->size()) != n)
      throw InputError("The landmark weights have " + std::to_string(weights->size()) + " values, but the model has " +
                       std::to_string(n) + " vertices.");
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

  Eigen::VectorXd b;
  if (start) {
    if (start->size() != np)
      throw InputError("The start of a landmark fit has " + std::to_string(start->size()) + " parameters, expected " +
                       std::to_string(np) + ".");
    b = *start;
    if (!b.allFinite() || b[5] <= 0) throw InputError("The start of a landmark fit is not a valid pose.");
  } else {
    b = linear_start(pr);
  }
  clamp_units(basis, b);

  LandmarkFitResult result;
  double cost = pr.cost(b);
  result.initial_rms = std::sqrt(cost / pr.weight_sum);
  const Eigen::VectorXd sqrt_w2 = pr.w.cwiseSqrt().replicate(1, 2).transpose().reshaped();  // per row of J
  double lambda = 1e-3;
  Eigen::VectorXd g;
  bool converged = false;
  for (int it = 0; it < kMaxIterations && cost > 0 && !converged; ++it) {
    result.iterations = it + 1;
    basis.shape_into(b.tail(basis.free_count()), g);
    const Pose pose = pose_of(b);
    Eigen::MatrixXd J = projection_jacobian(pose, g, basis.animation_basis());
    J = sqrt_w2.asDiagonal() * J;
    const Eigen::Matrix2Xd p = project(pose, g);
    const Eigen::VectorXd r = sqrt_w2.cwiseProduct((p - pr.target).reshaped());
    const Eigen::MatrixXd H = J.transpose() * J;
    const Eigen::VectorXd grad = J.transpose() * r;

    // A unit held at a bound that the gradient pushes further out stays put this step.
    std::vector<int> free;
    for (int j = 0; j < np; ++j) {
      if (j >= kPoseParams) {
        const UnitRange& range = basis.range(j - kPoseParams);
        if ((b[j] <= range.lo && grad[j] > 0) || (b[j] >= range.hi && grad[j] < 0)) continue;
      }
      free.push_back(j);
    }
    const int nf = static_cast<int>(free.size());
    Eigen::MatrixXd Hf(nf, nf);
    Eigen::VectorXd gf(nf);
    for (int a = 0; a < nf; ++a) {
      gf[a] = grad[free[a]];
      for (int c = 0; c < nf; ++c) Hf(a, c) = H(free[a], free[c]);
    }
    // Marquardt's scaling by diag(H) copes with degrees, pixels and unit amplitudes in one
    // step; the floor keeps a parameter the weights leave unconstrained from dividing by 0.
    Eigen::VectorXd D = Hf.diagonal().cwiseMax(1e-12 * std::max(1.0, Hf.diagonal().maxCoeff()));

    bool improved = false;
    for (int tries = 0; tries < 30 && !improved; ++tries) {
      Eigen::MatrixXd Ha = Hf;
      Ha.diagonal() += lambda * D;
      const Eigen::VectorXd delta = Ha.ldlt().solve(-gf);
      Eigen::VectorXd candidate = b;
      for (int a = 0; a < nf; ++a) candidate[free[a]] += delta[a];
      clamp_units(basis, candidate);
      const double c = candidate[5] > 0 && candidate.allFinite() ? pr.cost(candidate) : HUGE_VAL;
      if (c < cost) {
        const double step = (candidate - b).cwiseAbs().maxCoeff();
        const double gain = cost - c;
        b = candidate;
        cost = c;
        lambda = std::max(lambda / 3, 1e-12);
        improved = true;
        // Converged when the step no longer changes the answer at double precision.
        converged = gain <= 1e-14 * cost || step < 1e-12;
      } else {
        lambda *= 4;
      }
    }
    if (!improved) break;  // no step lowers the cost: at a (constrained) minimum
  }
  for (int k = 0; k < 3; ++k) b[k] = wrap_degrees(b[k]);
  result.b = b;
  result.rms = std::sqrt(cost / pr.weight_sum);
  return result;
}

Eigen::VectorXd fit_parameters_to_landmarks(const ShapeBasis& basis, const Eigen::Matrix2Xd& target,
                                            const std::vector<double>* weights, std::optional<Eigen::VectorXd> start) {
  return fit_landmarks(basis, target, weights, std::move(start)).b;
}

Fit fit_from_landmark_file(const ShapeBasis& basis, const std::string& pts_path) {
  const Eigen::Matrix2Xd points = read_pts(pts_path);
  if (points.cols() != basis.vertex_count())
    throw InputError("The landmark file '" + pts_path + "' has " + std::to_string(points.cols()) +
                     " points, but the Candide model has " + std::to_string(basis.vertex_count()) + " vertices.");
  return parameters_to_fit(fit_parameters_to_landmarks(basis, points), basis);
}

}  // namespace candide
