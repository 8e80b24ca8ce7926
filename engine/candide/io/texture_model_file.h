#pragma once
// The texture model's file (texture.bin in a model folder): the magic "CNDTXM01", then
// int32 width, height, photometric normalisation (0/1), pixel count n, mode count k,
// training size, a double for the variance kept, and n + k + n·k floats (mean, eigenvalues,
// modes column by column), all little-endian as the machine writes them.
#include <string>

#include "candide/texture/texture_model.h"

namespace candide {

// Atomic (io/atomic_file.h).
void save_texture_model(const std::string& path, const TextureModel& model);
// Throws InputError naming the file on any defect (missing, truncated, wrong sizes,
// a non-finite value, trailing data).
TextureModel load_texture_model(const std::string& path);

}  // namespace candide
