#pragma once
// The AAM gradient's file (aam.bin in a model folder): the magic "CNDAAM01", int32 rows and
// columns, then rows·cols floats of G column by column. The matrix only: the directed search
// (adapt/directed_search.h) makes its GradientMatrix of it.
#include <Eigen/Core>
#include <string>

namespace candide {

// Atomic (io/atomic_file.h).
void save_gradient_matrix(const std::string& path, const Eigen::MatrixXf& G);
// Throws InputError naming the file when it is missing, not such a file, of inconsistent
// sizes or holds a non-finite value.
Eigen::MatrixXf load_gradient_matrix(const std::string& path);

}  // namespace candide
