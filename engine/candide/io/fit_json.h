#pragma once
// The fit file (engine/README.md, "The fit file"): {"rotation_deg":[x,y,z], "translation_px":[x,y],
// "scale":s, "au":{name:value}, "su":{name:value}}.
#include <nlohmann/json.hpp>
#include <string>

#include "candide/geometry/fit.h"

namespace candide {

nlohmann::json fit_to_json(const Fit& fit);
// `where` names the source in error messages (a file path).
Fit fit_from_json(const nlohmann::json& j, const std::string& where);

Fit read_fit_file(const std::string& path);
void write_fit_file(const std::string& path, const Fit& fit);

}  // namespace candide
