#include "candide/fit/shape_from_landmarks.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>

#include "candide/geometry/fit.h"
#include "candide/geometry/projection.h"
#include "candide/fit/landmark_fit.h"
#include "candide/fit/marquardt_step.h"
#include "candide/util/input_error.h"

namespace candide {
namespace {

// The problem in the unknowns q = [σ_U | b_1 | … | b_K]; σ first, so the arrow's tip is
// the top-left block.
struct Joint {
  Joint(const ShapeBasis& b, const Eigen::MatrixXd* bl) : basis(b), blend(bl) {}
  const ShapeBasis& basis;
  const Eigen::MatrixXd* blend;
  std::vector<Eigen::Matrix2Xd> target;  // NaN of weight-0 points zeroed
  std::vector<Eigen::VectorXd> w;        // per landmark
  std::vector<Eigen::VectorXd> row_w;    // √w per stacked row [u0 v0 u1 v1 …]
  Eigen::MatrixXd SU;                    // the solved units' columns of S (3n×u)
  Eigen::VectorXd sigma0_all, sigma0;    // prior, all units / the solved ones
  Eigen::VectorXd basis_sigma_u;         // the basis' σ on U (already folded into basis.base())
  Eigen::VectorXd base_shift;            // S(σ0_all − basis σ) on the unsolved units: added to every shape
  double lo = -1, hi = 1, pull = 1;
  LandmarkPrior frame_prior = {};        // on each frame's pitch, yaw and AUs
  int u = 0, nb = 0, K = 0;

  int size() const { return u + K * nb; }
  int frame_offset(int f) const { return u + f * nb; }

  void shape_of(const Eigen::VectorXd& q, int f, Eigen::VectorXd& g) const {
    basis.shape_into(q.segment(frame_offset(f) + kPoseParams, nb - kPoseParams), g);
    g += base_shift;
    if (u) g.noalias() += SU * (q.head(u) - basis_sigma_u);
  }
  Eigen::Matrix2Xd landmarks(const Eigen::Matrix2Xd& p) const { return blend ? Eigen::Matrix2Xd(p * blend->transpose()) : p; }

  double frame_cost(const Eigen::VectorXd& q, int f) const {
    Eigen::VectorXd g;
    shape_of(q, f, g);
    const Eigen::Matrix2Xd l = landmarks(project(pose_of(q.segment(frame_offset(f), nb)), g));
    return ((l - target[f]).colwise().squaredNorm().transpose().array() * w[f].array()).sum();
  }
  // μx (θx − cx)² + μy (θy − cy)² + μα‖α‖² of frame f.
  double frame_prior_cost(const Eigen::VectorXd& q, int f) const {
    const auto b = q.segment(frame_offset(f), nb);
    return frame_prior.pitch_pull * std::pow(b[0] - frame_prior.pitch_centre, 2) +
           frame_prior.yaw_pull * std::pow(b[1] - frame_prior.yaw_centre, 2) +
           frame_prior.unit_pull * b.tail(nb - kPoseParams).squaredNorm();
  }
  double data_cost(const Eigen::VectorXd& q) const {
    double c = 0;
    for (int f = 0; f < K; ++f) c += frame_cost(q, f);
    return c;
  }
  double cost(const Eigen::VectorXd& q) const {
    double c = data_cost(q) + pull * (q.head(u) - sigma0).squaredNorm();
    for (int f = 0; f < K; ++f) c += frame_prior_cost(q, f);
    return c;
  }

  // Bounds: σ_U in [lo, hi]; a frame's AUs in the basis' ranges; the pose is free.
  bool bounded(int j, double& l, double& h) const {
    if (j < u) {
      l = lo;
      h = hi;
      return true;
    }
    const int local = (j - u) % nb;
    if (local < kPoseParams) return false;
    const UnitRange& r = basis.range(local - kPoseParams);
    l = r.lo;
    h = r.hi;
    return true;
  }
  void clamp(Eigen::VectorXd& q) const {
    double l, h;
    for (int j = 0; j < size(); ++j)
      if (bounded(j, l, h)) q[j] = std::clamp(q[j], l, h);
  }

  Eigen::MatrixXd landmark_jacobian(const Eigen::MatrixXd& J) const { return blend ? blended_jacobian(*blend, J) : J; }
};

// The arrow-shaped normal equations: H_σσ, and per frame H_ff and H_fσ, with the gradient.
struct Normal {
  Eigen::MatrixXd ss;
  std::vector<Eigen::MatrixXd> ff, fs;
  Eigen::VectorXd gs;
  std::vector<Eigen::VectorXd> gf;
};

Normal normal_equations(const Joint& jp, const Eigen::VectorXd& q, const Eigen::MatrixXd& columns) {
  Normal ne;
  ne.ss = Eigen::MatrixXd::Zero(jp.u, jp.u);
  ne.gs = Eigen::VectorXd::Zero(jp.u);
  Eigen::VectorXd g;
  for (int f = 0; f < jp.K; ++f) {
    const Eigen::VectorXd bf = q.segment(jp.frame_offset(f), jp.nb);
    jp.shape_of(q, f, g);
    const Pose pose = pose_of(bf);
    // Columns: the pose, the frame's AUs, then the solved shape units.
    const Eigen::MatrixXd J = jp.row_w[f].asDiagonal() * jp.landmark_jacobian(projection_jacobian(pose, g, columns));
    const Eigen::VectorXd r = jp.row_w[f].cwiseProduct((jp.landmarks(project(pose, g)) - jp.target[f]).reshaped());
    const auto Jb = J.leftCols(jp.nb);
    const auto Js = J.rightCols(jp.u);
    ne.ff.push_back(Jb.transpose() * Jb);
    ne.fs.push_back(Jb.transpose() * Js);
    ne.gf.push_back(Jb.transpose() * r);
    // The frame prior: μ on the frame block's diagonal, μ times the value in its gradient.
    Eigen::VectorXd mu = Eigen::VectorXd::Zero(jp.nb);
    mu[0] = jp.frame_prior.pitch_pull;
    mu[1] = jp.frame_prior.yaw_pull;
    mu.tail(jp.nb - kPoseParams).setConstant(jp.frame_prior.unit_pull);
    ne.ff.back().diagonal() += mu;
    Eigen::VectorXd centre = Eigen::VectorXd::Zero(jp.nb);
    centre[0] = jp.frame_prior.pitch_centre;
    centre[1] = jp.frame_prior.yaw_centre;
    ne.gf.back() += mu.cwiseProduct(bf - centre);
    ne.ss.noalias() += Js.transpose() * Js;
    ne.gs.noalias() += Js.transpose() * r;
  }
  ne.ss.diagonal().array() += jp.pull;
  ne.gs += jp.pull * (q.head(jp.u) - jp.sigma0);
  return ne;
}

// A unit held at a bound that the gradient pushes further out stays put this step: its row
// and column become the identity and its gradient 0.
void hold(Eigen::MatrixXd& H, Eigen::VectorXd& grad, std::vector<Eigen::MatrixXd*> couplings, int j, bool row_major) {
  H.row(j).setZero();
  H.col(j).setZero();
  H(j, j) = 1;
  grad[j] = 0;
  for (Eigen::MatrixXd* c : couplings) {
    if (row_major)
      c->row(j).setZero();
    else
      c->col(j).setZero();
  }
}

// One damped step δ of the arrow system (H + λ diag H) δ = −g, by the Schur complement onto σ.
Eigen::VectorXd damped_step(const Joint& jp, Normal ne, const Eigen::VectorXd& q, double lambda) {
  const int u = jp.u, nb = jp.nb;
  double l, h;
  auto held = [&](int j, double grad) { return jp.bounded(j, l, h) && ((q[j] <= l && grad > 0) || (q[j] >= h && grad < 0)); };
  for (int j = 0; j < u; ++j)
    if (held(j, ne.gs[j])) {
      std::vector<Eigen::MatrixXd*> c;
      for (auto& m : ne.fs) c.push_back(&m);
      hold(ne.ss, ne.gs, c, j, /*row_major=*/false);
    }
  for (int f = 0; f < jp.K; ++f)
    for (int a = kPoseParams; a < nb; ++a)
      if (held(jp.frame_offset(f) + a, ne.gf[f][a])) hold(ne.ff[f], ne.gf[f], {&ne.fs[f]}, a, /*row_major=*/true);

  // Marquardt's scaling by the diagonal copes with degrees, pixels and unit amplitudes in one
  // step; the floor keeps a parameter the weights leave unconstrained from dividing by 0.
  auto damp = [lambda](Eigen::MatrixXd& H) {
    const double floor = 1e-12 * std::max(1.0, H.diagonal().maxCoeff());
    H.diagonal() += lambda * H.diagonal().cwiseMax(floor);
  };
  Eigen::MatrixXd S = ne.ss;
  if (u) damp(S);
  Eigen::VectorXd rhs = -ne.gs;
  std::vector<Eigen::LDLT<Eigen::MatrixXd>> inv;
  for (int f = 0; f < jp.K; ++f) {
    damp(ne.ff[f]);
    inv.emplace_back(ne.ff[f]);
    if (u) {
      const Eigen::MatrixXd X = inv[f].solve(ne.fs[f]);  // H_ff⁻¹ H_fσ
      S.noalias() -= ne.fs[f].transpose() * X;
      rhs.noalias() += X.transpose() * ne.gf[f];
    }
  }
  Eigen::VectorXd delta(jp.size());
  const Eigen::VectorXd ds = u ? Eigen::VectorXd(S.ldlt().solve(rhs)) : Eigen::VectorXd();
  delta.head(u) = ds;
  for (int f = 0; f < jp.K; ++f) {
    Eigen::VectorXd r = -ne.gf[f];
    if (u) r.noalias() -= ne.fs[f] * ds;
    delta.segment(jp.frame_offset(f), nb) = inv[f].solve(r);
  }
  return delta;
}

}  // namespace

std::vector<int> shape_units_seen(const ShapeBasis& basis, const Eigen::MatrixXd* blend) {
  const Eigen::MatrixXd& S = basis.shape_basis();
  const int n = basis.vertex_count();
  std::vector<int> seen;
  for (int j = 0; j < S.cols(); ++j) {
    Eigen::Matrix3Xd d = Eigen::Map<const Eigen::Matrix3Xd>(S.col(j).data(), 3, n);
    if (blend) d = d * blend->transpose();
    if (d.cwiseAbs().maxCoeff() > 1e-9) seen.push_back(j);
  }
  return seen;
}

std::vector<int> depth_only_shape_units(const Model& model) {
  std::vector<int> depth;
  for (size_t j = 0; j < model.shape_units.size(); ++j) {
    const Eigen::VectorXd& d = model.shape_units[j].delta;  // 3n, interleaved x y z
    double in_plane = 0, along_z = 0;
    for (Eigen::Index i = 0; i + 2 < d.size(); i += 3) {
      in_plane = std::max({in_plane, std::abs(d[i]), std::abs(d[i + 1])});
      along_z = std::max(along_z, std::abs(d[i + 2]));
    }
    if (in_plane < 1e-12 && along_z > 0) depth.push_back(static_cast<int>(j));
  }
  return depth;
}

ShapeFitResult fit_shape_to_frames(const ShapeBasis& basis, const std::vector<LandmarkFrame>& frames,
                                   const ShapeFitSettings& s) {
  if (frames.empty()) throw InputError("A shape fit needs the landmarks of at least one frame.");
  if (!(s.lo <= s.hi) || !std::isfinite(s.lo) || !std::isfinite(s.hi) || !std::isfinite(s.pull) || s.pull < 0)
    throw InputError("The shape-unit range of a shape fit is empty or its pull is not a finite number ≥ 0.");
  const Eigen::MatrixXd* blend = s.blend ? &*s.blend : nullptr;
  if (blend && blend->cols() != basis.vertex_count())
    throw InputError("The landmark blend has " + std::to_string(blend->cols()) + " columns, but the Candide model has " +
                     std::to_string(basis.vertex_count()) + " vertices.");
  const int m = blend ? static_cast<int>(blend->rows()) : basis.vertex_count();
  const int units = static_cast<int>(basis.shape_basis().cols());
  const Eigen::VectorXd sigma0_all = s.prior ? *s.prior : basis.shape_parameters();
  if (sigma0_all.size() != units || !sigma0_all.allFinite())
    throw InputError("The shape prior has " + std::to_string(sigma0_all.size()) + " values, expected " +
                     std::to_string(units) + " finite ones.");
  std::vector<int> U = s.units.empty() ? shape_units_seen(basis, blend) : s.units;
  std::sort(U.begin(), U.end());
  U.erase(std::unique(U.begin(), U.end()), U.end());
  for (int j : U)
    if (j < 0 || j >= units) throw InputError("Shape unit " + std::to_string(j) + " is not one of the model's.");

  Joint jp(basis, blend);
  jp.K = static_cast<int>(frames.size());
  jp.u = static_cast<int>(U.size());
  jp.nb = kPoseParams + basis.free_count();
  jp.lo = s.lo;
  jp.hi = s.hi;
  jp.pull = s.pull;
  if (s.frame_prior) {
    for (double pull : {s.frame_prior->pitch_pull, s.frame_prior->yaw_pull, s.frame_prior->unit_pull})
      if (!std::isfinite(pull) || pull < 0) throw InputError("A frame prior weight of a shape fit is not a finite number ≥ 0.");
    jp.frame_prior = *s.frame_prior;
  }
  jp.sigma0_all = sigma0_all;
  jp.SU.resize(basis.shape_basis().rows(), jp.u);
  jp.sigma0.resize(jp.u);
  jp.basis_sigma_u.resize(jp.u);
  Eigen::VectorXd unsolved_shift = sigma0_all - basis.shape_parameters();
  for (int a = 0; a < jp.u; ++a) {
    jp.SU.col(a) = basis.shape_basis().col(U[a]);
    jp.sigma0[a] = sigma0_all[U[a]];
    jp.basis_sigma_u[a] = basis.shape_parameters()[U[a]];
    unsolved_shift[U[a]] = 0;
  }
  jp.base_shift = basis.shape_basis() * unsolved_shift;

  Eigen::VectorXd q(jp.size());
  q.head(jp.u) = jp.sigma0;
  double weight_sum = 0;
  ShapeBasis prior_basis = basis;
  prior_basis.set_shape_parameters(sigma0_all);
  for (int f = 0; f < jp.K; ++f) {
    const LandmarkFrame& fr = frames[f];
    const std::string which = "Frame " + std::to_string(f + 1) + " of " + std::to_string(jp.K) + " of a shape fit";
    if (fr.points.cols() != m)
      throw InputError(which + " has " + std::to_string(fr.points.cols()) + " points, expected " + std::to_string(m) + ".");
    Eigen::VectorXd w = Eigen::VectorXd::Ones(m);
    if (!fr.weights.empty()) {
      if (static_cast<int>(fr.weights.size()) != m)
        throw InputError(which + " has " + std::to_string(fr.weights.size()) + " weights for " + std::to_string(m) + " points.");
      for (int k = 0; k < m; ++k) {
        if (!std::isfinite(fr.weights[k]) || fr.weights[k] < 0)
          throw InputError(which + ": weight " + std::to_string(k) + " is not a finite number ≥ 0.");
        w[k] = fr.weights[k];
      }
    }
    Eigen::Matrix2Xd t = fr.points;
    int weighted = 0;
    for (int k = 0; k < m; ++k) {
      if (w[k] == 0) {
        t.col(k).setZero();
      } else {
        if (!t.col(k).allFinite()) throw InputError(which + ": point " + std::to_string(k) + " is not a finite point.");
        ++weighted;
      }
    }
    if (weighted < 4) throw InputError(which + " has " + std::to_string(weighted) + " weighted points; it needs at least 4.");
    weight_sum += w.sum();
    // The frame's own start: the pose and AUs fitted with σ at the prior (a linear start
    // refined), so the joint problem starts near its answer; a given start is refined too.
    const std::optional<Eigen::VectorXd>& start = fr.start;
    if (start && start->size() != jp.nb)
      throw InputError(which + ": the start has " + std::to_string(start->size()) + " parameters, expected " +
                       std::to_string(jp.nb) + ".");
    const std::vector<double> wv(w.data(), w.data() + m);
    q.segment(jp.frame_offset(f), jp.nb) =
        blend ? fit_blended_landmarks(prior_basis, *blend, t, &wv, start, {}, s.frame_prior).b
              : fit_landmarks(prior_basis, t, &wv, start, {}, s.frame_prior).b;
    jp.target.push_back(t);
    jp.row_w.push_back(w.cwiseSqrt().replicate(1, 2).transpose().reshaped());
    jp.w.push_back(std::move(w));
  }
  jp.clamp(q);

  Eigen::MatrixXd columns(basis.animation_basis().rows(), basis.free_count() + jp.u);
  columns << basis.animation_basis(), jp.SU;

  MarquardtProblem problem;
  problem.max_iterations = s.max_iterations;
  problem.linearise = [&](const Eigen::VectorXd& at) -> DampedStep {
    // The arrow system at `at`, solved again for each damping tried.
    return [&jp, from = at, ne = normal_equations(jp, at, columns)](double lambda) {
      return damped_step(jp, ne, from, lambda);
    };
  };
  problem.clamp = [&](Eigen::VectorXd& candidate) { jp.clamp(candidate); };
  problem.valid = [&](const Eigen::VectorXd& candidate) {
    bool valid = candidate.allFinite();
    for (int f = 0; f < jp.K && valid; ++f) valid = candidate[jp.frame_offset(f) + 5] > 0;
    return valid;
  };
  problem.cost = [&](const Eigen::VectorXd& candidate) { return jp.cost(candidate); };
  problem.converged = [](double previous, double now, double step) {
    return previous - now <= 1e-14 * now || step < 1e-12;
  };
  const MarquardtResult run = minimise_marquardt(problem, q);
  q = run.q;
  ShapeFitResult result;
  result.iterations = run.iterations;

  result.sigma = sigma0_all;
  for (int a = 0; a < jp.u; ++a) {
    result.sigma[U[a]] = q[a];
    if (q[a] <= s.lo + 1e-9 || q[a] >= s.hi - 1e-9) result.units_at_bound.push_back(U[a]);
  }
  result.solved_units = U;
  for (int f = 0; f < jp.K; ++f) {
    Eigen::VectorXd b = q.segment(jp.frame_offset(f), jp.nb);
    for (int k = 0; k < 3; ++k) b[k] = wrap_degrees(b[k]);
    result.frame_rms.push_back(std::sqrt(jp.frame_cost(q, f) / std::max(jp.w[f].sum(), 1e-300)));
    result.b.push_back(std::move(b));
  }
  result.rms = std::sqrt(jp.data_cost(q) / weight_sum);
  return result;
}

}  // namespace candide
