#include "candide/adapt/exhaustive_search.h"
#include "candide/adapt/exhaustive_search_names.h"

#include <algorithm>
#include <limits>

#include "candide/geometry/projection.h"
#include "candide/util/input_error.h"
#include "candide/util/stopwatch.h"

namespace candide {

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
  s.basis = ExplorationBasis::parameters;
  s.score_each_centre = true;
  s.predict_motion = false;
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
    : error_(error), settings_(settings) {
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

int ExhaustiveSearch::explore(Eigen::VectorXd& b, double& e, bool& e_known, bool first_stage, double window_scale,
                              int N, const CancelToken* cancel, AdaptResult& result) {
  const ShapeBasis& basis = error_.basis();
  const int dim = static_cast<int>(b.size());
  const int first = settings_.pose_free ? 0 : kPoseParams;
  // With the pose held, only identity columns are swept: no directions to work out.
  const ExplorationBasis kind = settings_.pose_free ? settings_.basis : ExplorationBasis::parameters;
  const bool centred = N % 2 == 1;
  const int middle = (N - 1) / 2;
  const bool cyclic = !first_stage && settings_.fine_cyclic;
  int steps = 0;
  Eigen::VectorXd trial = b, best_b = b;
  for (; steps < settings_.max_steps; ++steps) {
    if (cancelled(cancel)) { result.status = AdaptStatus::cancelled; break; }
    const Eigen::MatrixXd D = exploration_directions(kind, b, basis);
    const Eigen::VectorXd sweep_start = b;
    const double sweep_e = e;
    double best_e = std::numeric_limits<double>::infinity();
    bool moved = false;
    for (int i = first; i < dim; ++i) {
      if (cyclic) best_e = e;  // this parameter's best, against the current b
      double best_t = 0;
      // b moved by t along direction i (an AU past its range folds the mesh: it stays at the limit).
      auto score = [&](double t) {
        trial = b + t * D.col(i);
        if (i >= kPoseParams) {
          const UnitRange& r = basis.range(i - kPoseParams);
          trial[i] = std::clamp(trial[i], r.lo, r.hi);
        }
        const double et = error_(trial);
        if (et < best_e) { best_e = et; best_b = trial; best_t = t; }
        return et;
      };
      const double delta = window_scale * range_of(i, b), spacing = delta / (N - 1);
      double below = 0, above = 0;  // e at the centre's two neighbours
      for (int k = 0; k < N; ++k) {
        const bool centre = centred && k == middle;
        // The centre is b: once its error is known it needs no scoring again (the paper's
        // count scores it for every parameter of every step all the same).
        if (centre && (!first_stage || (e_known && !settings_.score_each_centre))) continue;
        const double ek = score(centre ? 0.0 : -0.5 * delta + delta * k / (N - 1));
        if (k == middle - 1) below = ek;
        if (k == middle + 1) above = ek;
        if (centre) {  // every centre is b: the current error
          if (!e_known) result.error_history.push_back(ek);  // e(b⁰)
          e = ek;
          e_known = true;
        }
      }
      if (cyclic && settings_.parabolic_steps && centred) {
        // The minimum of the parabola through the errors at −spacing, 0 and +spacing, within
        // two spacings, when it is not (nearly) where the sweep already looked.
        const double curvature = below - 2 * e + above;
        if (curvature > 0) {
          const double t = std::clamp(spacing * (below - above) / (2 * curvature), -2 * spacing, 2 * spacing);
          if (std::abs(t - best_t) > 0.1 * spacing) score(t);
        }
      }
      if (cyclic && best_e < e) { b = best_b; e = best_e; moved = true; }
    }
    if (cyclic) {
      // A level ends at a sweep that moved nothing, or that gained too little to go on for.
      if (!moved || sweep_e - e < settings_.level_tolerance * sweep_e) { ++steps; break; }
      if (settings_.pattern_moves) {  // continue the sweep's move once (Hooke & Jeeves)
        trial = b + (b - sweep_start);
        clamp_parameters(trial, basis);
        const double ep = error_(trial);
        if (ep < e) { b = trial; e = ep; }
      }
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

AdaptResult ExhaustiveSearch::adapt(const AdaptInput& input, const CancelToken* cancel) {
  const Stopwatch clock;
  prepare_error(error_, input, settings_.error);
  const long count0 = error_.evaluations();
  const ShapeBasis& basis = error_.basis();
  const int dim = kPoseParams + basis.free_count();
  const int first = settings_.pose_free ? 0 : kPoseParams;
  AdaptResult result;
  Eigen::VectorXd b = input.start;
  clamp_parameters(b, basis);
  const int N = settings_.values;
  // With N odd the window's centre is b itself, so e(b) comes out of the first step's sweep
  // (and the paper's count is exactly dim(b)·N·T + n_refi); with N even it costs one more.
  bool e_known = false;
  double e = 0;
  if (settings_.predict_motion && settings_.pose_free && last_result_.size() == b.size() && input.start == last_result_) {
    // The next frame of a track: the search starts where the last frame's motion, continued,
    // puts the face, when that scores better than the last fit itself.
    Eigen::VectorXd predicted = b + settings_.prediction_gain * (last_result_ - last_start_);
    clamp_parameters(predicted, basis);
    const double ep = error_(predicted), eb = error_(b);
    if (ep < eb) b = predicted;
    e = std::min(ep, eb);
    e_known = true;
    result.error_history.push_back(e);
  } else if (N % 2 == 0 || first >= dim) {
    e = error_(b);
    e_known = true;
    result.error_history.push_back(e);
  }
  const Eigen::VectorXd b0 = b;

  // Exploration stage.
  last_steps_ = explore(b, e, e_known, true, 1.0, N, cancel, result);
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
      const double ek = error_(trial);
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
    last_fine_steps_ += explore(b, e, e_known, false, spacing * (Nf - 1), Nf, cancel, result);
  }
  result.b = b;
  result.error = e;
  last_start_ = input.start;
  last_result_ = b;
  result.evaluations = error_.evaluations() - count0;
  result.ms = clock.ms();
  return result;
}

}  // namespace candide
