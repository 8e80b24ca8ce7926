#pragma once
// The exhaustive search's settings by the names options and project files use for them.
#include <string>

#include "candide/adapt/exhaustive_search.h"

namespace candide {

// The settings `--search` and a project's adapter.search name: "default" (the settings
// above) or "paper" (paper_exhaustive_settings); InputError for another name. And back:
// "paper" when `s` has the paper's grid (N, no fine levels, the parameters), else "default".
ExhaustiveSettings exhaustive_settings_named(const std::string& name);
const char* exhaustive_settings_name(const ExhaustiveSettings& s);

}  // namespace candide
