#include "gui/shape_drag_fit.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>

#include "geometry/fit.h"
#include "geometry/projection.h"

namespace candide::gui {

namespace {
constexpr int kMaxIterations = 60;
// A weak pull of σ toward where the drag started (pixels² per unit²): far below what a
// dragged vertex weighs, but it keeps the units the image cannot see (depth units such as
// "Cheeks z" in a frontal view) from drifting to a bound on a flat direction.
constexpr double kSigmaPrior = 1.0;

struct Problem {
  const ShapeBasis& basis;
  const Eigen::Matrix2Xd& target;
  Eigen::VectorXd w;       // per vertex
  Eigen::VectorXd sigma0;  // the σ folded into basis.base()
  int k, m;                // free AUs, shape units

  // The shape for q = [b | σ]: ḡ + Sσ0 + Aα + S(σ − σ0).
  Eigen::VectorXd shape(const Eigen::VectorXd& q) const {
    Eigen::VectorXd g = basis.shape(q.segment(kPoseParams, k));
    g.noalias() += basis.shape_basis() * (q.tail(m) - sigma0);
    return g;
  }
  double cost(const Eigen::VectorXd& q) const {
    const Eigen::Matrix2Xd p = project(pose_of(q), shape(q));
    return ((p - target).colwise().squaredNorm().transpose().array() * w.array()).sum() +
           kSigmaPrior * (q.tail(m) - sigma0).squaredNorm();
  }
  double lo(int j) const { return j < kPoseParams + k ? basis.range(j - kPoseParams).lo : kShapeUnitLo; }
  double hi(int j) const { return j < kPoseParams + k ? basis.range(j - kPoseParams).hi : kShapeUnitHi; }
  void clamp(Eigen::VectorXd& q) const {
    for (int j = kPoseParams; j < q.size(); ++j) q[j] = std::clamp(q[j], lo(j), hi(j));
  }
};
}  // namespace

ShapeDragFit fit_landmarks_with_shape(const ShapeBasis& basis, const Eigen::Matrix2Xd& target,
                                      const std::vector<double>& weights, const Eigen::VectorXd& start_b) {
  const int n = basis.vertex_count();
  Problem pr{basis, target, Eigen::Map<const Eigen::VectorXd>(weights.data(), n), basis.shape_parameters(),
             basis.free_count(), static_cast<int>(basis.shape_parameters().size())};
  const int np = kPoseParams + pr.k + pr.m;
  Eigen::VectorXd q(np);
  q << start_b, pr.sigma0;
  pr.clamp(q);
  Eigen::MatrixXd deformation(3 * n, pr.k + pr.m);
  deformation << basis.animation_basis(), basis.shape_basis();
  const Eigen::VectorXd sqrt_w2 = pr.w.cwiseSqrt().replicate(1, 2).transpose().reshaped();

  double cost = pr.cost(q), lambda = 1e-3;
  for (int it = 0; it < kMaxIterations && cost > 0; ++it) {
    const Eigen::VectorXd g = pr.shape(q);
    const Pose pose = pose_of(q);
    const Eigen::MatrixXd J = sqrt_w2.asDiagonal() * projection_jacobian(pose, g, deformation);
    const Eigen::VectorXd r = sqrt_w2.cwiseProduct((project(pose, g) - target).reshaped());
    Eigen::MatrixXd H = J.transpose() * J;
    Eigen::VectorXd grad = J.transpose() * r;
    H.bottomRightCorner(pr.m, pr.m).diagonal().array() += kSigmaPrior;
    grad.tail(pr.m) += kSigmaPrior * (q.tail(pr.m) - pr.sigma0);
    std::vector<int> free;
    for (int j = 0; j < np; ++j) {
      const bool held = j >= kPoseParams && ((q[j] <= pr.lo(j) && grad[j] > 0) || (q[j] >= pr.hi(j) && grad[j] < 0));
      if (!held) free.push_back(j);
    }
    const int nf = static_cast<int>(free.size());
    Eigen::MatrixXd Hf(nf, nf);
    Eigen::VectorXd gf(nf);
    for (int a = 0; a < nf; ++a) {
      gf[a] = grad[free[a]];
      for (int c = 0; c < nf; ++c) Hf(a, c) = H(free[a], free[c]);
    }
    // Marquardt's diag(H) scaling, floored so a unit no weighted vertex moves stays still.
    const Eigen::VectorXd D = Hf.diagonal().cwiseMax(1e-12 * std::max(1.0, Hf.diagonal().maxCoeff()));
    bool improved = false;
    for (int tries = 0; tries < 30 && !improved; ++tries) {
      Eigen::MatrixXd Ha = Hf;
      Ha.diagonal() += lambda * D;
      const Eigen::VectorXd delta = Ha.ldlt().solve(-gf);
      Eigen::VectorXd candidate = q;
      for (int a = 0; a < nf; ++a) candidate[free[a]] += delta[a];
      pr.clamp(candidate);
      const double c = candidate[5] > 0 && candidate.allFinite() ? pr.cost(candidate) : HUGE_VAL;
      if (c < cost) {
        const double gain = cost - c;
        q = candidate;
        cost = c;
        lambda = std::max(lambda / 3, 1e-12);
        improved = true;
        if (gain <= 1e-12 * cost) it = kMaxIterations;  // converged
      } else {
        lambda *= 4;
      }
    }
    if (!improved) break;
  }
  ShapeDragFit out;
  out.b = q.head(kPoseParams + pr.k);
  out.sigma = q.tail(pr.m);
  out.rms = std::sqrt(cost / std::max(1e-12, pr.w.sum()));
  return out;
}

}  // namespace candide::gui
