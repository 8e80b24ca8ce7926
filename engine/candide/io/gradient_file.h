#pragma once
// The AAM gradient's file (aam.bin in a model folder): the magic "CNDAAM01", int32 rows and
// columns, then rows·cols floats of G column by column.
#include <string>

#include "candide/adapt/directed_search.h"

namespace candide {

// Atomic (io/atomic_file.h).
void save_gradient_matrix(const std::string& path, const GradientMatrix& gradient);
// Throws InputError naming the file when it is missing, not such a file, of inconsistent
// sizes or holds a non-finite value.
GradientMatrix load_gradient_matrix(const std::string& path);

}  // namespace candide
