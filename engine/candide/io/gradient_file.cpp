#include "candide/io/gradient_file.h"

#include <cstdint>
#include <cstring>

#include "candide/io/atomic_file.h"
#include "candide/util/input_error.h"

namespace candide {
namespace {
const char kMagic[8] = {'C', 'N', 'D', 'A', 'A', 'M', '0', '1'};
}

void save_gradient_matrix(const std::string& path, const Eigen::MatrixXf& G) {
  std::string out(kMagic, 8);
  const int32_t rows = static_cast<int32_t>(G.rows()), cols = static_cast<int32_t>(G.cols());
  out.append(reinterpret_cast<const char*>(&rows), 4);
  out.append(reinterpret_cast<const char*>(&cols), 4);
  out.append(reinterpret_cast<const char*>(G.data()), sizeof(float) * G.size());
  write_file_atomically(path, out);
}

Eigen::MatrixXf load_gradient_matrix(const std::string& path) {
  const std::string data = read_text_file(path, "AAM gradient file");
  if (data.size() < 16 || std::memcmp(data.data(), kMagic, 8) != 0)
    throw InputError("The file '" + path + "' is not a Candide AAM gradient file.");
  int32_t rows, cols;
  std::memcpy(&rows, data.data() + 8, 4);
  std::memcpy(&cols, data.data() + 12, 4);
  if (rows <= 0 || cols <= 0 || rows > 1 << 24 || cols > 1024 ||
      data.size() != 16 + sizeof(float) * size_t(rows) * size_t(cols))
    throw InputError("The AAM gradient file '" + path + "' has inconsistent sizes.");
  Eigen::MatrixXf G(rows, cols);
  std::memcpy(G.data(), data.data() + 16, sizeof(float) * G.size());
  if (!G.allFinite()) throw InputError("The AAM gradient file '" + path + "' holds a non-finite value.");
  return G;
}

}  // namespace candide
