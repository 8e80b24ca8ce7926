#include "candide/adapt/directed_search.h"

#include <Eigen/Dense>
#include <cmath>

#include "candide/adapt/exhaustive_search.h"
#include "candide/geometry/projection.h"
#include "candide/util/input_error.h"
#include "candide/util/stopwatch.h"

namespace candide {

std::vector<double> GradientMatrix::displacements(int i) {
  if (i < 3) return {1.0, 2.0, 4.0};        // degrees
  if (i < 5) return {1.0, 2.0, 4.0};        // pixels
  if (i == 5) return {0.01, 0.02, 0.04};    // fraction of s
  return {0.05, 0.1, 0.2};                  // AU values
}

void GradientMatrix::set(const Eigen::MatrixXf& G) {
  G_ = G;
  // G† = (GᵀG)⁻¹Gᵀ, by a rank-revealing solve so a parameter the texture cannot see (an AU
  // of a hidden region) does not blow up the update.
  const Eigen::MatrixXd Gd = G.cast<double>();
  Eigen::MatrixXd GtG = Gd.transpose() * Gd;
  pinv_ = GtG.completeOrthogonalDecomposition().solve(Gd.transpose()).cast<float>();
}

GradientMatrix GradientMatrix::train(TextureError& error, const std::vector<cv::Mat>& frames,
                                     const std::vector<Eigen::VectorXd>& fits) {
  if (frames.empty() || frames.size() != fits.size())
    throw InputError("Training the AAM gradient needs at least one frame with its fit.");
  const int n = error.image().pixel_count();
  const int dim = static_cast<int>(fits[0].size());
  Eigen::MatrixXf G = Eigen::MatrixXf::Zero(n, dim);
  Eigen::VectorXf rp, rm;
  for (size_t f = 0; f < frames.size(); ++f) {
    error.set_frame(frames[f]);
    for (int i = 0; i < dim; ++i) {
      const auto ds = displacements(i);
      for (double d : ds) {
        const double delta = i == 5 ? d * fits[f][5] : d;
        Eigen::VectorXd bp = fits[f], bm = fits[f];
        bp[i] += delta;
        bm[i] -= delta;
        error.residual(bp, rp);
        error.residual(bm, rm);
        G.col(i) += (rp - rm) / float(2 * delta * ds.size() * frames.size());
      }
    }
  }
  GradientMatrix gm;
  gm.set(G);
  return gm;
}

DirectedSearch::DirectedSearch(TextureError& error, const GradientMatrix& gradient, DirectedSettings settings)
    : error_(error), gradient_(gradient), settings_(settings) {
  if (gradient.empty()) throw InputError("The AAM search needs a trained gradient matrix (run `candide train`).");
  if (gradient.G().rows() != error.image().pixel_count() ||
      gradient.G().cols() != kPoseParams + error.basis().free_count())
    throw InputError("The AAM gradient matrix was trained for another texture size or other free units.");
}

AdaptResult DirectedSearch::adapt(const AdaptInput& input, const CancelToken* cancel) {
  const Stopwatch clock;
  // The AAM works on the residual of Eq. 4: r = x − x̂.
  prepare_error(error_, input, ErrorKind::pca);
  const long count0 = error_.evaluations();
  AdaptResult result;
  Eigen::VectorXd b = input.start;
  clamp_parameters(b, error_.basis());
  Eigen::VectorXf r;
  double e = error_.counted_residual(b, r);
  result.error_history.push_back(e);
  for (int it = 0; it < settings_.max_iterations; ++it) {
    if (cancelled(cancel)) { result.status = AdaptStatus::cancelled; break; }
    const Eigen::VectorXd db = -(gradient_.pseudo_inverse() * r).cast<double>();  // Eq. 5
    bool improved = false;
    double mu = 1.0;
    for (int h = 0; h < settings_.step_halvings; ++h, mu *= 0.5) {
      Eigen::VectorXd trial = b + mu * db;  // Eq. 6
      clamp_parameters(trial, error_.basis());
      Eigen::VectorXf rt;
      const double et = error_.counted_residual(trial, rt);
      if (et < e) {
        b = trial;
        e = et;
        r = rt;
        improved = true;
        break;
      }
    }
    result.error_history.push_back(e);
    if (!improved) break;  // converged: no step along −G†r lowers the error
  }
  result.b = b;
  result.error = e;
  result.evaluations = error_.evaluations() - count0;
  result.ms = clock.ms();
  return result;
}

}  // namespace candide
