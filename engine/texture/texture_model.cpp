#include "texture/texture_model.h"

#include <Eigen/SVD>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <sstream>

#include "io/atomic_file.h"
#include "util/input_error.h"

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

void TextureModel::reconstruct(const Eigen::VectorXf& x, Eigen::VectorXf& xhat) const {
  if (modes_.cols() == 0) {
    xhat = mean_;
    return;
  }
  xhat = x - mean_;
  coeffs_.noalias() = modes_.transpose() * xhat;
  xhat = mean_;
  xhat.noalias() += modes_ * coeffs_;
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

namespace {
const char kMagic[8] = {'C', 'N', 'D', 'T', 'X', 'M', '0', '1'};

template <typename T>
void put(std::string& out, const T& v) {
  out.append(reinterpret_cast<const char*>(&v), sizeof(T));
}

struct Reader {
  const std::string& data;
  const std::string& path;
  size_t pos = 0;
  template <typename T>
  T get() {
    if (pos + sizeof(T) > data.size()) throw InputError("The texture model '" + path + "' is truncated.");
    T v;
    std::memcpy(&v, data.data() + pos, sizeof(T));
    pos += sizeof(T);
    return v;
  }
  void floats(float* out, size_t count) {
    if (count > (data.size() - pos) / sizeof(float)) throw InputError("The texture model '" + path + "' is truncated.");
    std::memcpy(out, data.data() + pos, count * sizeof(float));
    pos += count * sizeof(float);
    for (size_t i = 0; i < count; ++i)
      if (!std::isfinite(out[i])) throw InputError("The texture model '" + path + "' holds a non-finite value.");
  }
};
}  // namespace

void TextureModel::save(const std::string& path) const {
  std::string out(kMagic, 8);
  put<int32_t>(out, settings.width);
  put<int32_t>(out, settings.height);
  put<int32_t>(out, settings.photometric_normalization ? 1 : 0);
  put<int32_t>(out, size());
  put<int32_t>(out, mode_count());
  put<int32_t>(out, training_size_);
  put<double>(out, variance_kept_);
  out.append(reinterpret_cast<const char*>(mean_.data()), sizeof(float) * mean_.size());
  out.append(reinterpret_cast<const char*>(eigenvalues_.data()), sizeof(float) * eigenvalues_.size());
  out.append(reinterpret_cast<const char*>(modes_.data()), sizeof(float) * modes_.size());
  write_file_atomically(path, out);
}

TextureModel TextureModel::load(const std::string& path) {
  const std::string data = read_text_file(path, "texture model");
  if (data.size() < 8 || std::memcmp(data.data(), kMagic, 8) != 0)
    throw InputError("The file '" + path + "' is not a Candide texture model.");
  Reader r{data, path, 8};
  TextureModel tm;
  tm.settings.width = r.get<int32_t>();
  tm.settings.height = r.get<int32_t>();
  tm.settings.photometric_normalization = r.get<int32_t>() != 0;
  const int n = r.get<int32_t>(), k = r.get<int32_t>();
  tm.training_size_ = r.get<int32_t>();
  tm.variance_kept_ = r.get<double>();
  // The product in 64 bits: two int32 sizes from a damaged file must not overflow.
  if (n <= 0 || k < 0 || k > n || tm.settings.width <= 0 || tm.settings.height <= 0 ||
      int64_t(n) > int64_t(tm.settings.width) * tm.settings.height)
    throw InputError("The texture model '" + path + "' has inconsistent sizes.");
  tm.mean_.resize(n);
  r.floats(tm.mean_.data(), n);
  tm.eigenvalues_.resize(k);
  r.floats(tm.eigenvalues_.data(), k);
  tm.modes_.resize(n, k);
  r.floats(tm.modes_.data(), size_t(n) * k);
  if (r.pos != data.size()) throw InputError("The texture model '" + path + "' has trailing data.");
  return tm;
}

}  // namespace candide
