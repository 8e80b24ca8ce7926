#include <cstdlib>
#include <filesystem>

#include "cli/commands.h"
#include "candide/util/input_error.h"

namespace candide::cli {

std::string resolve_model_path(const std::string& option) {
  if (!option.empty()) return option;
  if (const char* env = std::getenv("CANDIDE_MODEL"); env && *env) return env;
  for (const std::string& p : {std::string(CANDIDE_ASSETS_DIR) + "/candide3.wfm", std::string("assets/candide3.wfm")})
    if (std::filesystem::exists(p)) return p;
  throw InputError(
      "No Candide-3 model found: pass --model, set CANDIDE_MODEL, or run the set-up (the model is at "
      "http://www.icg.isy.liu.se/candide/).");
}

}  // namespace candide::cli
