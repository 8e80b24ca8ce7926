#include "adapt/exhaustive_search.h"

#include <algorithm>
#include <limits>

#include "geometry/projection.h"
#include "util/input_error.h"
#include "util/stopwatch.h"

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

ExhaustiveSearch::ExhaustiveSearch(TextureError& error, ExhaustiveSettings settings)
    : error_(error), settings_(settings) {
  if (settings_.values < 2) throw InputError("The exhaustive search needs at least 2 values per parameter.");
}

double ExhaustiveSearch::range_of(int i, const Eigen::VectorXd& b) const {
  if (i < 3) return settings_.rotation_range_deg;
  if (i < 5) return settings_.translation_range_px;
  if (i == 5) return settings_.scale_range_fraction * b[5];
  return settings_.au_range;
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
  const Eigen::VectorXd b0 = b;
  const int N = settings_.values;
  // With N odd the window's centre is b itself, so e(b) comes out of the first step's
  // sweep and the count is exactly dim(b)·N·T + n_refi, as in the paper; with N even the
  // current error costs one evaluation more.
  const bool centred = N % 2 == 1 && first < dim;
  double e = centred ? 0.0 : error_(b);

  // Exploration stage.
  int steps = 0;
  Eigen::VectorXd trial = b;
  for (; steps < settings_.max_steps; ++steps) {
    if (cancelled(cancel)) { result.status = AdaptStatus::cancelled; break; }
    int best_i = -1;
    double best_v = 0, best_e = std::numeric_limits<double>::infinity();
    for (int i = first; i < dim; ++i) {
      const double delta = range_of(i, b);
      trial = b;
      for (int k = 0; k < N; ++k) {
        trial[i] = (centred && 2 * k == N - 1) ? b[i] : b[i] - 0.5 * delta + delta * k / (N - 1);
        if (i >= kPoseParams) {  // an AU past its range folds the mesh: stay at the limit
          const UnitRange& r = basis.range(i - kPoseParams);
          trial[i] = std::clamp(trial[i], r.lo, r.hi);
        }
        const double ek = error_(trial);
        if (centred && 2 * k == N - 1) e = ek;  // every centre is b: the current error
        if (ek < best_e) { best_e = ek; best_i = i; best_v = trial[i]; }
      }
    }
    if (steps == 0) result.error_history.push_back(e);
    if (!(best_e < e)) { ++steps; break; }  // no decrease this step: T counts it, then stop
    b[best_i] = best_v;
    e = best_e;
    result.error_history.push_back(e);
  }
  last_steps_ = steps;

  // Search stage along the direction the exploration took.
  const Eigen::VectorXd dir = b - b0;
  if (result.status != AdaptStatus::cancelled && dir.squaredNorm() > 0) {
    const Eigen::VectorXd bT = b;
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
  result.b = b;
  result.error = e;
  result.evaluations = error_.evaluations() - count0;
  result.ms = clock.ms();
  return result;
}

}  // namespace candide
