#pragma once
// The fast path of reading a project (io/project_file.h): one pass over the text that turns
// each element of "frames" straight into a ProjectFrame, with no JSON DOM and no per-value
// allocation, and leaves the few other members as a small nlohmann::json object for the
// usual checks. It takes only what the checked reader would take unchanged (plain ASCII
// strings without escapes, JSON numbers, the known keys once each, values in range); on
// anything else it answers false and the checked reader reads the text, so every message
// about a broken file stays that reader's.
#include <nlohmann/json.hpp>
#include <string_view>
#include <vector>

#include "candide/io/project_file.h"

namespace candide {

// True when `text` was taken: `header` holds every top-level member but "frames" (parsed by
// nlohmann), `frames` the elements of "frames" in file order (their numbers not yet checked
// against the media's length or for repeats).
bool scan_project_text(std::string_view text, nlohmann::json& header, std::vector<ProjectFrame>& frames);

}  // namespace candide
