#include "candide/adapt/exhaustive_search.h"
#include "candide/adapt/exhaustive_search_names.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <Eigen/Cholesky>

#include "candide/geometry/projection.h"
#include "candide/util/input_error.h"
#include "candide/util/stopwatch.h"

namespace candide {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}  // namespace

void prepare_error(TextureError& error, const AdaptInput& input, ErrorKind kind) {
  if (!input.gray || input.gray->empty() || input.gray->type() != CV_8UC1)
    throw InputError("An adapter needs an 8-bit grey frame.");
  error.set_kind(kind);
  if (kind == ErrorKind::previous) {
    if (input.previous_reconstruction) {
      error.set_reference(*input.previous_reconstruction);
    } else if (input.previous_gray) {
      // x̂_{f−1} from the neighbour's frame and fit: one warp and one PCA projection.
      Eigen::VectorXf x, xhat;
      error.set_frame(*input.previous_gray);
      error.texture(input.start, x);
      error.model().reconstruct(x, xhat);
      error.set_reference(xhat);
    } else {
      error.set_reference(error.model().mean());  // no neighbour: the model's mean
    }
  }
  error.set_frame(*input.gray);
}

ExhaustiveSettings paper_exhaustive_settings() {
  ExhaustiveSettings s;
  s.values = 11;
  s.fine_levels = 0;
  s.fine_cyclic = false;
  s.fine_pattern_moves = 0;
  s.fine_newton_step = false;
  s.basis = ExplorationBasis::parameters;
  s.reuse_scores = false;
  return s;
}

ExhaustiveSettings exhaustive_settings_named(const std::string& name) {
  if (name == "paper") return paper_exhaustive_settings();
  if (name == "default") return ExhaustiveSettings();
  throw InputError("'" + name.substr(0, 40) + "' is not an exhaustive search (default or paper).");
}

const char* exhaustive_settings_name(const ExhaustiveSettings& s) {
  const ExhaustiveSettings p = paper_exhaustive_settings();
  const bool paper = s.values == p.values && s.fine_levels == p.fine_levels && s.basis == p.basis;
  return paper ? "paper" : "default";
}

ExhaustiveSearch::ExhaustiveSearch(TextureError& error, ExhaustiveSettings settings)
    : error_(error), settings_(settings), scores_(error) {
  if (settings_.values < 2) throw InputError("The exhaustive search needs at least 2 values per parameter.");
  if (settings_.fine_levels > 0 && settings_.fine_values < 2)
    throw InputError("The exhaustive search's fine levels need at least 2 values per parameter.");
}

double ExhaustiveSearch::range_of(int i, const Eigen::VectorXd& b) const {
  if (i < 3) return settings_.rotation_range_deg;
  if (i < 5) return settings_.translation_range_px;
  if (i == 5) return settings_.scale_range_fraction * b[5];
  return settings_.au_range;
}

int ExhaustiveSearch::explore(Eigen::VectorXd& b, double& e, bool first_stage, double window_scale, int N,
                              const CancelToken* cancel, AdaptResult& result) {
  const ShapeBasis& basis = error_.basis();
  const int dim = static_cast<int>(b.size());
  const int first = settings_.pose_free ? 0 : kPoseParams;
  // With the pose held, only identity columns are swept: no directions to work out.
  const ExplorationBasis kind = settings_.pose_free ? settings_.basis : ExplorationBasis::parameters;
  const bool centred = N % 2 == 1;
  const bool cyclic = !first_stage && settings_.fine_cyclic;
  const bool newton = cyclic && centred && settings_.fine_newton_step;
  int steps = 0;
  Eigen::VectorXd trial = b, best_b = b, swept_from = b;
  Eigen::VectorXd below(dim), above(dim), spacing(dim);  // the Newton step's, per direction
  for (; steps < settings_.max_steps; ++steps) {
    if (cancelled(cancel)) { result.status = AdaptStatus::cancelled; break; }
    const Eigen::MatrixXd D = exploration_directions(kind, b, basis);
    double best_e = std::numeric_limits<double>::infinity();
    bool moved = false;
    for (int i = first; i < dim; ++i) {
      if (cyclic) best_e = e;  // this parameter's best, against the current b
      const double delta = window_scale * range_of(i, b);
      spacing[i] = delta / (N - 1);
      for (int k = 0; k < N; ++k) {
        const bool centre = centred && 2 * k == N - 1;
        if (centre && !first_stage) continue;  // b itself: its error e is known
        const double t = centre ? 0.0 : -0.5 * delta + delta * k / (N - 1);
        trial = b + t * D.col(i);
        bool clamped = false;
        if (i >= kPoseParams) {  // an AU past its range folds the mesh: stay at the limit
          const UnitRange& r = basis.range(i - kPoseParams);
          const double v = std::clamp(trial[i], r.lo, r.hi);
          clamped = v != trial[i];
          trial[i] = v;
        }
        const double ek = score(trial);
        if (centre) e = ek;  // every centre is b: the current error
        if (ek < best_e) { best_e = ek; best_b = trial; }
        if (newton && 2 * k == N - 3) below[i] = clamped ? kNaN : ek;  // b − one spacing
        if (newton && 2 * k == N + 1) above[i] = clamped ? kNaN : ek;  // b + one spacing
      }
      if (cyclic && best_e < e) { b = best_b; e = best_e; moved = true; }
    }
    if (steps == 0 && first_stage && centred) result.error_history.push_back(e);  // e(b⁰)
    if (cyclic) {
      if (!moved) {  // every direction was scored about this b
        if (newton) newton_step(D, below, above, spacing, first, b, e);
        ++steps;
        break;
      }
      pattern_moves(swept_from, b, e);
      swept_from = b;
      result.error_history.push_back(e);
      continue;
    }
    if (!(best_e < e)) { ++steps; break; }  // no decrease this step: T counts it, then stop
    b = best_b;
    e = best_e;
    result.error_history.push_back(e);
  }
  return steps;
}

bool ExhaustiveSearch::measure_curvature(const Eigen::MatrixXd& D, const Eigen::VectorXd& spacing, int first,
                                         const Eigen::VectorXd& b) {
  // J's column i: the residual's change per unit of d_i, (r(b + h d_i) − r(b − h d_i)) / 2h.
  // Eq. 7's residual is x − x̂_{f−1}, whose reference cancels in the difference; Eq. 4's is
  // x − x̂ (the texture less its reconstruction).
  const int dim = static_cast<int>(b.size());
  const bool eq4 = error_.kind() == ErrorKind::pca;
  jacobian_.setZero(error_.model().size(), dim);
  for (int i = first; i < dim; ++i) {
    const Eigen::VectorXd step = spacing[i] * D.col(i);
    last_jacobian_warps_ += 2;
    if (eq4) {
      error_.residual(b + step, plus_);
      error_.residual(b - step, minus_);
    } else if (!error_.texture(b + step, plus_) || !error_.texture(b - step, minus_)) {
      return false;  // flat: no texture to differentiate
    }
    jacobian_.col(i) = (plus_ - minus_).cast<double>() / (2 * spacing[i]);
  }
  curvature_.noalias() = 2 * jacobian_.transpose() * jacobian_;
  return true;
}

void ExhaustiveSearch::newton_step(const Eigen::MatrixXd& D, const Eigen::VectorXd& below,
                                   const Eigen::VectorXd& above, const Eigen::VectorXd& spacing, int first,
                                   Eigen::VectorXd& b, double& e) {
  // One curvature a frame: measured at the first level's end and kept for the finer levels
  // (in units of the directions it does not depend on the spacing).
  if (curvature_.size() == 0 && !measure_curvature(D, spacing, first, b)) return;
  std::vector<int> free;  // the directions with both neighbours scored unclamped
  for (int i = first; i < b.size(); ++i)
    if (!std::isnan(below[i]) && !std::isnan(above[i])) free.push_back(i);
  const int m = static_cast<int>(free.size());
  if (m == 0) return;
  Eigen::VectorXd gradient(m);
  Eigen::MatrixXd H(m, m);
  for (int a = 0; a < m; ++a) {
    gradient[a] = (above[free[a]] - below[free[a]]) / (2 * spacing[free[a]]);
    for (int c = 0; c < m; ++c) H(a, c) = curvature_(free[a], free[c]);
  }
  const Eigen::LDLT<Eigen::MatrixXd> ldlt(H);
  if (ldlt.info() != Eigen::Success) return;
  Eigen::VectorXd t = -ldlt.solve(gradient);
  double reach = 0;  // the step's largest move, in spacings of its direction
  for (int a = 0; a < m; ++a) reach = std::max(reach, std::abs(t[a]) / spacing[free[a]]);
  if (!(reach > 0) || !std::isfinite(reach)) return;
  if (reach > 2) t *= 2 / reach;
  Eigen::VectorXd trial = b;
  for (int a = 0; a < m; ++a) trial += t[a] * D.col(free[a]);
  clamp_parameters(trial, error_.basis());
  ++last_newton_points_;
  const double et = score(trial);
  if (et < e) { b = trial; e = et; }
}

void ExhaustiveSearch::pattern_moves(const Eigen::VectorXd& from, Eigen::VectorXd& b, double& e) {
  const Eigen::VectorXd move = b - from;
  Eigen::VectorXd trial;
  for (int r = 0; r < settings_.fine_pattern_moves; ++r) {
    trial = b + move;
    clamp_parameters(trial, error_.basis());
    ++last_pattern_points_;
    const double et = score(trial);
    if (!(et < e)) break;
    b = trial;
    e = et;
  }
}

AdaptResult ExhaustiveSearch::adapt(const AdaptInput& input, const CancelToken* cancel) {
  const Stopwatch clock;
  prepare_error(error_, input, settings_.error);
  scores_.clear();  // a new frame and reference
  last_points_ = 0;
  last_pattern_points_ = 0;
  last_newton_points_ = 0;
  last_jacobian_warps_ = 0;
  curvature_.resize(0, 0);  // measured again on this frame
  const long count0 = error_.evaluations();
  const ShapeBasis& basis = error_.basis();
  const int dim = kPoseParams + basis.free_count();
  const int first = settings_.pose_free ? 0 : kPoseParams;
  AdaptResult result;
  Eigen::VectorXd b = input.start;
  clamp_parameters(b, basis);
  const Eigen::VectorXd b0 = b;
  const int N = settings_.values;
  // With N odd the window's centre is b itself, so e(b) comes out of the first step's
  // sweep and the count is exactly dim(b)·N·T + n_refi, as in the paper; with N even the
  // current error costs one evaluation more.
  const bool centred = N % 2 == 1 && first < dim;
  double e = centred ? 0.0 : score(b);
  if (!centred) result.error_history.push_back(e);

  // Exploration stage.
  last_steps_ = explore(b, e, true, 1.0, N, cancel, result);
  last_fine_steps_ = 0;

  // Search stage along the direction the exploration took.
  const Eigen::VectorXd dir = b - b0;
  if (result.status != AdaptStatus::cancelled && dir.squaredNorm() > 0) {
    const Eigen::VectorXd bT = b;
    Eigen::VectorXd trial;
    for (int k = 1; k <= settings_.refinement_values; ++k) {
      // μ in (0, 1]: continue the move by up to its own length (motion between frames tends
      // to persist beyond the exploration's coarse last step).
      const double mu = double(k) / settings_.refinement_values;
      trial = bT + mu * dir;
      clamp_parameters(trial, basis);
      const double ek = score(trial);
      if (ek < e) { e = ek; b = trial; }
    }
    result.error_history.push_back(e);
  }

  // Coarse to fine (not in the paper): level ℓ spaces its values Δ_i/(N−1)/2^ℓ apart and
  // sweeps fine_values of them about b, so its window is (fine_values − 1) spacings wide.
  const int Nf = settings_.fine_values;
  double spacing = 1.0 / (N - 1);  // as a fraction of Δ_i
  // With the pose held (the decoupled adapter's AU step) the levels do not run: with them
  // that adapter tracked worse on the smooth synthetic profile, at more evaluations (tests/bench/RESULTS.md,
  // "The paper's Figure 6 experiment"), presumably because a finer α fitted to a pose that
  // is a little off bends the mesh toward that pose, and its next frame starts from the mesh.
  const int levels = settings_.pose_free ? settings_.fine_levels : 0;
  for (int level = 0; level < levels && result.status != AdaptStatus::cancelled; ++level) {
    spacing *= 0.5;
    last_fine_steps_ += explore(b, e, false, spacing * (Nf - 1), Nf, cancel, result);
  }
  result.b = b;
  result.error = e;
  result.evaluations = error_.evaluations() - count0;
  result.ms = clock.ms();
  return result;
}

}  // namespace candide
