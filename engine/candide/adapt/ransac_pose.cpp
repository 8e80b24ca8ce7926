#include "candide/adapt/ransac_pose.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <random>

#include "candide/geometry/projection.h"

namespace candide {

bool solve_affine_camera(const Eigen::Matrix2Xd& image, const Eigen::Matrix3Xd& points,
                         const std::vector<int>& indices, CameraMatrix& M, double min_conditioning) {
  const int k = static_cast<int>(indices.size());
  if (k < 4) return false;
  Eigen::Vector3d pm = Eigen::Vector3d::Zero();
  Eigen::Vector2d um = Eigen::Vector2d::Zero();
  for (int i : indices) {
    pm += points.col(i);
    um += image.col(i);
  }
  pm /= k;
  um /= k;
  Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
  Eigen::Matrix<double, 2, 3> UP = Eigen::Matrix<double, 2, 3>::Zero();
  for (int i : indices) {
    const Eigen::Vector3d p = points.col(i) - pm;
    C += p * p.transpose();
    UP += (image.col(i) - um) * p.transpose();
  }
  // The eigenvalues of the scatter are the squared spreads along the principal axes.
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig;
  eig.computeDirect(C, Eigen::EigenvaluesOnly);
  const Eigen::Vector3d ev = eig.eigenvalues();  // ascending
  if (!(ev[2] > 0) || !(ev[0] > min_conditioning * min_conditioning * ev[2])) return false;
  const Eigen::Matrix<double, 2, 3> B = C.ldlt().solve(UP.transpose()).transpose();
  M.leftCols<3>() = B;
  M.col(3) = um - B * pm;
  return M.allFinite();
}

Eigen::VectorXd reprojection_distances(const Pose& pose, const Eigen::Matrix2Xd& image,
                                       const Eigen::Matrix3Xd& points) {
  const CameraMatrix M = camera_matrix(pose);
  Eigen::Matrix2Xd q = M.leftCols<3>() * points;
  q.colwise() += M.col(3);
  return (q - image).colwise().norm().transpose();
}

namespace {

double squared_residual(const Pose& pose, const Eigen::Matrix2Xd& obs, const Eigen::VectorXd& g) {
  return (project(pose, g) - obs).squaredNorm();
}

Pose add(Pose p, const Eigen::Matrix<double, 6, 1>& d) {
  p.rx += d[0]; p.ry += d[1]; p.rz += d[2];
  p.tx += d[3]; p.ty += d[4]; p.scale += d[5];
  return p;
}

double angle_difference(double a, double b) { return std::abs(std::remainder(a - b, 360.0)); }

bool similar(const Pose& a, const Pose& b, double deg, double px) {
  return angle_difference(a.rx, b.rx) < deg && angle_difference(a.ry, b.ry) < deg &&
         angle_difference(a.rz, b.rz) < deg && std::abs(a.tx - b.tx) < px && std::abs(a.ty - b.ty) < px &&
         std::abs(a.scale - b.scale) < 0.01 * deg * b.scale;
}

// MSAC score and inlier flags of a pose over all matches (no allocation: it runs per sample).
PoseHypothesis score(const Pose& pose, const Eigen::Matrix2Xd& image, const Eigen::Matrix3Xd& points, double T,
                     std::vector<char>* inlier) {
  const CameraMatrix M = camera_matrix(pose);
  const double T2 = T * T;
  PoseHypothesis h;
  h.pose = pose;
  if (inlier) inlier->assign(image.cols(), 0);
  for (int i = 0; i < image.cols(); ++i) {
    const double d2 = (M.leftCols<3>() * points.col(i) + M.col(3) - image.col(i)).squaredNorm();
    const bool in = d2 < T2;  // NaN (a broken pose) counts as an outlier
    h.cost += in ? d2 : T2;
    h.inliers += in;
    if (inlier) (*inlier)[i] = in;
  }
  return h;
}

std::vector<int> indices_of(const std::vector<char>& flags) {
  std::vector<int> idx;
  for (int i = 0; i < static_cast<int>(flags.size()); ++i)
    if (flags[i]) idx.push_back(i);
  return idx;
}

}  // namespace

Pose refine_pose(const Eigen::Matrix2Xd& image, const Eigen::Matrix3Xd& points, const std::vector<int>& indices,
                 Pose start, int iterations) {
  const int k = static_cast<int>(indices.size());
  if (k < 3) return start;  // 6 unknowns need at least 3 points
  Eigen::VectorXd g(3 * k);
  Eigen::Matrix2Xd obs(2, k);
  for (int j = 0; j < k; ++j) {
    g.segment<3>(3 * j) = points.col(indices[j]);
    obs.col(j) = image.col(indices[j]);
  }
  const Eigen::MatrixXd no_units(3 * k, 0);
  Pose p = start;
  double cost = squared_residual(p, obs, g);
  for (int it = 0; it < iterations; ++it) {
    const Eigen::MatrixXd J = projection_jacobian(p, g, no_units);
    const Eigen::Matrix2Xd r = obs - project(p, g);
    const Eigen::Map<const Eigen::VectorXd> rv(r.data(), 2 * k);
    Eigen::Matrix<double, 6, 6> H = J.transpose() * J;
    // A touch of Levenberg damping: near-planar inliers leave the out-of-plane rotations
    // weakly determined, and the step must stay finite.
    H.diagonal() *= 1.0 + 1e-6;
    H.diagonal().array() += 1e-12;
    Eigen::Matrix<double, 6, 1> d = H.ldlt().solve(J.transpose() * rv);
    if (!d.allFinite()) break;
    const double shrink = std::max({1.0, d.head<3>().cwiseAbs().maxCoeff() / 5.0, std::abs(d[5]) / (0.1 * p.scale)});
    d /= shrink;
    // Accept only a decrease (halving the step a few times), so a refit never worsens.
    bool accepted = false;
    for (int h = 0; h < 4 && !accepted; ++h, d *= 0.5) {
      const Pose q = add(p, d);
      const double c = squared_residual(q, obs, g);
      if (c < cost) {
        accepted = true;
        p = q;
        const double gain = cost - c;
        cost = c;
        if (gain < 1e-10 * (1 + cost)) return p;
      }
    }
    if (!accepted) break;
  }
  return p;
}

RansacPoseResult estimate_pose_ransac(const Eigen::Matrix2Xd& image, const Eigen::Matrix3Xd& points,
                                      const RansacSettings& s) {
  RansacPoseResult result;
  const int n = static_cast<int>(image.cols());
  if (n < 4 || points.cols() != n) return result;
  const double T = s.threshold_px;
  const int keep = std::max(1, s.hypotheses);
  std::mt19937 rng(s.seed);
  std::uniform_int_distribution<int> pick(0, n - 1);

  // The best distinct minimal-sample poses: twice as many as asked, since refits merge some.
  std::vector<PoseHypothesis> top;
  std::vector<int> sample(4);
  CameraMatrix M;
  for (int it = 0; it < s.iterations; ++it) {
    for (int j = 0; j < 4; ++j) {
      int i;
      do i = pick(rng);
      while (std::find(sample.begin(), sample.begin() + j, i) != sample.begin() + j);
      sample[j] = i;
    }
    ++result.samples;
    if (!solve_affine_camera(image, points, sample, M, s.min_conditioning)) {
      ++result.degenerate;
      continue;
    }
    const PoseHypothesis h = score(pose_from_camera_matrix(M), image, points, T, nullptr);
    if (h.inliers < 4) continue;
    auto twin = std::find_if(top.begin(), top.end(), [&](const PoseHypothesis& o) { return similar(o.pose, h.pose, 1.0, 1.0); });
    if (twin != top.end()) {
      if (h.cost < twin->cost) *twin = h;
    } else if (static_cast<int>(top.size()) < 2 * keep) {
      top.push_back(h);
    } else {
      auto worst = std::max_element(top.begin(), top.end(), [](auto& a, auto& b) { return a.cost < b.cost; });
      if (h.cost < worst->cost) *worst = h;
    }
  }
  if (top.empty()) return result;

  // Refit: inliers of the minimal pose → Gauss–Newton → inliers again → Gauss–Newton, so a
  // match first misjudged by the noisy minimal pose gets a second chance.
  std::vector<char> flags;
  for (PoseHypothesis& h : top) {
    Pose p = h.pose;
    for (int round = 0; round < 2; ++round) {
      score(p, image, points, T, &flags);
      p = refine_pose(image, points, indices_of(flags), p, s.refine_iterations);
    }
    h = score(p, image, points, T, nullptr);
  }
  std::sort(top.begin(), top.end(), [](auto& a, auto& b) { return a.cost < b.cost; });
  for (const PoseHypothesis& h : top) {
    const bool dup = std::any_of(result.hypotheses.begin(), result.hypotheses.end(),
                                 [&](const PoseHypothesis& o) { return similar(o.pose, h.pose, 0.1, 0.1); });
    if (!dup && h.inliers >= 4) result.hypotheses.push_back(h);
    if (static_cast<int>(result.hypotheses.size()) == keep) break;
  }
  if (result.hypotheses.empty()) return result;
  score(result.hypotheses[0].pose, image, points, T, &result.inlier);
  result.ok = true;
  return result;
}

}  // namespace candide
