#pragma once
// Reader for the Candide `.wfm` text format (engine/README.md, "The model file"). Every failure is
// an InputError whose message names the file, the line and what was expected.
#include <istream>
#include <string>

#include "candide/model/model.h"

namespace candide {

Model read_model_file(const std::string& path);

// `name` is used in error messages only.
Model parse_model(std::istream& in, const std::string& name);

}  // namespace candide
