#include "candide/io/texture_model_file.h"

#include <cmath>
#include <cstdint>
#include <cstring>

#include "candide/io/atomic_file.h"
#include "candide/util/input_error.h"

namespace candide {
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
    // A model of one training frame has no modes: its empty arrays have no storage at all.
    if (count == 0) return;
    if (count > (data.size() - pos) / sizeof(float)) throw InputError("The texture model '" + path + "' is truncated.");
    std::memcpy(out, data.data() + pos, count * sizeof(float));
    pos += count * sizeof(float);
    for (size_t i = 0; i < count; ++i)
      if (!std::isfinite(out[i])) throw InputError("The texture model '" + path + "' holds a non-finite value.");
  }
};
}  // namespace

void save_texture_model(const std::string& path, const TextureModel& m) {
  std::string out(kMagic, 8);
  put<int32_t>(out, m.settings.width);
  put<int32_t>(out, m.settings.height);
  put<int32_t>(out, m.settings.photometric_normalization ? 1 : 0);
  put<int32_t>(out, m.size());
  put<int32_t>(out, m.mode_count());
  put<int32_t>(out, m.training_size());
  put<double>(out, m.variance_kept());
  // Empty arrays (a model of one frame has no modes) have no storage: nothing to append.
  const auto append_floats = [&out](const float* v, Eigen::Index count) {
    if (count > 0) out.append(reinterpret_cast<const char*>(v), sizeof(float) * size_t(count));
  };
  append_floats(m.mean().data(), m.mean().size());
  append_floats(m.eigenvalues().data(), m.eigenvalues().size());
  append_floats(m.modes().data(), m.modes().size());
  write_file_atomically(path, out);
}

TextureModel load_texture_model(const std::string& path) {
  const std::string data = read_text_file(path, "texture model");
  if (data.size() < 8 || std::memcmp(data.data(), kMagic, 8) != 0)
    throw InputError("The file '" + path + "' is not a Candide texture model.");
  Reader r{data, path, 8};
  TextureSettings settings;
  settings.width = r.get<int32_t>();
  settings.height = r.get<int32_t>();
  settings.photometric_normalization = r.get<int32_t>() != 0;
  const int n = r.get<int32_t>(), k = r.get<int32_t>();
  const int training_size = r.get<int32_t>();
  const double variance_kept = r.get<double>();
  // The product in 64 bits: two int32 sizes from a damaged file must not overflow.
  if (n <= 0 || k < 0 || k > n || settings.width <= 0 || settings.height <= 0 ||
      int64_t(n) > int64_t(settings.width) * settings.height)
    throw InputError("The texture model '" + path + "' has inconsistent sizes.");
  Eigen::VectorXf mean(n), eigenvalues(k);
  Eigen::MatrixXf modes(n, k);
  r.floats(mean.data(), n);
  r.floats(eigenvalues.data(), k);
  r.floats(modes.data(), size_t(n) * k);
  if (r.pos != data.size()) throw InputError("The texture model '" + path + "' has trailing data.");
  return TextureModel::from_parts(settings, std::move(mean), std::move(modes), std::move(eigenvalues), variance_kept,
                                  training_size);
}

}  // namespace candide
