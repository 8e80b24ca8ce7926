#include "candide/texture/texture_model.h"

#include <Eigen/SVD>
#include <cmath>

#include "candide/util/input_error.h"

namespace candide {

TextureModel TextureModel::train(const std::vector<Eigen::VectorXf>& samples, double variance_fraction,
                                 int max_modes) {
  if (samples.empty()) throw InputError("A texture model needs at least one training texture.");
  const int n = static_cast<int>(samples[0].size());
  const int m = static_cast<int>(samples.size());
  TextureModel tm;
  tm.training_size_ = m;
  tm.mean_ = Eigen::VectorXf::Zero(n);
  for (const auto& s : samples) {
    if (s.size() != n) throw InputError("Training textures differ in size.");
    tm.mean_ += s;
  }
  tm.mean_ /= static_cast<float>(m);
  tm.modes_.resize(n, 0);
  tm.eigenvalues_.resize(0);
  if (m < 2) return tm;  // mean only
  // Thin SVD of the centred data (n×m, m ≪ n): the left singular vectors are the modes.
  Eigen::MatrixXd D(n, m);
  for (int j = 0; j < m; ++j) D.col(j) = (samples[j] - tm.mean_).cast<double>();
  Eigen::BDCSVD<Eigen::MatrixXd> svd(D, Eigen::ComputeThinU);
  const Eigen::VectorXd sv = svd.singularValues();
  const Eigen::VectorXd var = sv.array().square() / double(m - 1);
  const double total = var.sum();
  if (!(total > 0)) return tm;
  int keep = 0;
  double acc = 0;
  while (keep < var.size() && keep < max_modes && acc < variance_fraction * total && var[keep] > 1e-12 * total) {
    acc += var[keep];
    ++keep;
  }
  tm.modes_ = svd.matrixU().leftCols(keep).cast<float>();
  tm.eigenvalues_ = var.head(keep).cast<float>();
  tm.variance_kept_ = acc / total;
  return tm;
}

namespace {

// Eq. 3's x̂ = x̄ + X ξ with ξ = Xᵀ(x − x̄) in `xi`; xhat holds x − x̄ in between, so the
// only other memory touched is xi, the caller's.
template <typename Coefficients>
void reconstruct_with(const Eigen::VectorXf& x, const Eigen::VectorXf& mean, const Eigen::MatrixXf& modes,
                      Coefficients& xi, Eigen::VectorXf& xhat) {
  xhat = x - mean;
  xi.noalias() = modes.transpose() * xhat;
  xhat = mean;
  xhat.noalias() += modes * xi;
}

}  // namespace

void TextureModel::reconstruct(const Eigen::VectorXf& x, Eigen::VectorXf& xhat) const {
  const Eigen::Index k = modes_.cols();
  if (k == 0) {
    xhat = mean_;
    return;
  }
  if (k <= kStackModes) {
    Eigen::Matrix<float, Eigen::Dynamic, 1, 0, kStackModes, 1> xi(k);  // no allocation
    reconstruct_with(x, mean_, modes_, xi, xhat);
  } else {
    Eigen::VectorXf xi(k);
    reconstruct_with(x, mean_, modes_, xi, xhat);
  }
}

double TextureModel::residual_error(const Eigen::VectorXf& x, Eigen::VectorXf* residual) const {
  Eigen::VectorXf xhat;
  reconstruct(x, xhat);
  if (residual) {
    *residual = x - xhat;
    return residual->squaredNorm();
  }
  return (x - xhat).squaredNorm();
}

TextureModel TextureModel::from_parts(const TextureSettings& settings, Eigen::VectorXf mean, Eigen::MatrixXf modes,
                                      Eigen::VectorXf eigenvalues, double variance_kept, int training_size) {
  if (mean.size() == 0 || modes.rows() != mean.size() || eigenvalues.size() != modes.cols())
    throw InputError("A texture model's mean, modes and eigenvalues disagree in size.");
  TextureModel tm;
  tm.settings = settings;
  tm.mean_ = std::move(mean);
  tm.modes_ = std::move(modes);
  tm.eigenvalues_ = std::move(eigenvalues);
  tm.variance_kept_ = variance_kept;
  tm.training_size_ = training_size;
  return tm;
}

}  // namespace candide
