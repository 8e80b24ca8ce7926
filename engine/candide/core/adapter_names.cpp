#include "candide/core/adapter_names.h"

#include <algorithm>

namespace candide {

const std::vector<std::string>& adapter_names() {
  static const std::vector<std::string> names = {"aam", "exhaustive", "decoupled"};
  return names;
}

bool is_adapter_name(const std::string& name) {
  const auto& names = adapter_names();
  return std::find(names.begin(), names.end(), name) != names.end();
}

}  // namespace candide
